# The two commands of the README.
#   make demo  - build the engine and CLI, draw the gallery and one fracture
#   make test  - everything CI checks (scripts/ci.sh)

.PHONY: demo test bench clean

demo:
	cargo build --release
	mkdir -p out
	./target/release/splitter gallery -o out/gallery.png
	./target/release/splitter break --velocity 25 --seed 7 -o out/fracture.svg
	./target/release/splitter break --velocity 25 --seed 7 -o out/fracture.json
	./target/release/splitter bench --velocity 20
	./target/release/splitter bench --velocity 40
	@echo "wrote out/gallery.png, out/fracture.svg, out/fracture.json"

test:
	bash scripts/ci.sh

bench:
	cargo bench -p splitter --bench pipeline

clean:
	cargo clean
	rm -rf out
