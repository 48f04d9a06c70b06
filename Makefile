# The two commands of the README.
#   make demo  - build the engine, the wasm module and the web app, then
#                serve the 3D simulator at http://127.0.0.1:$(PORT)/
#   make test  - everything CI checks (scripts/ci.sh): Rust, wasm, browser
# And a few more:
#   make gallery - the CLI's pictures: out/gallery.png, out/fracture.{svg,json,glb}
#   make bench   - criterion benchmarks of the engine and the physics
#   make wheel   - the Python package: target/wheels/splitter_glass-*.whl
#   make npm     - the npm package: target/npm/splitter-glass-<version>.tgz

PORT ?= 8080

.PHONY: demo web test gallery bench wheel npm clean

demo: web
	@echo ""
	@echo "Splitter is running at http://127.0.0.1:$(PORT)/  (Ctrl+C stops it)"
	@echo ""
	cd web && npx vite preview --host 127.0.0.1 --port $(PORT) --strictPort

web:
	bash scripts/setup.sh
	bash scripts/build-wasm.sh
	bash scripts/npm.sh
	cd web && npm run build

test:
	bash scripts/ci.sh

gallery:
	cargo build --release -p splitter-cli
	mkdir -p out
	./target/release/splitter gallery -o out/gallery.png
	./target/release/splitter break --velocity 25 --seed 7 -o out/fracture.svg
	./target/release/splitter break --velocity 25 --seed 7 -o out/fracture.json
	./target/release/splitter break --velocity 25 --seed 7 -o out/fracture.glb
	./target/release/splitter bench --velocity 20
	./target/release/splitter bench --velocity 40
	@echo "wrote out/gallery.png, out/fracture.svg, out/fracture.json, out/fracture.glb"

bench:
	cargo bench -p splitter --bench pipeline
	cargo bench -p splitter-sim

wheel:
	bash scripts/wheel.sh

npm:
	bash scripts/npm.sh

clean:
	cargo clean
	rm -rf out web/dist web/src/wasm packages/splitter-glass/dist
