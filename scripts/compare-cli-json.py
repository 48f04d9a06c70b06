"""Runs the same N random `splitter break` inputs through two CLI binaries A
and B and compares their JSON byte for byte (issue 15, point 6: normal
inputs give the same fracture bit for bit).

Usage: python3 scripts/compare-cli-json.py A B N SEED [hard] [common]

Normal inputs: sides 0.3-3 m, thickness 3-12 mm, every glass, 1-3 strikes
inside the pane at 5-60 m/s. `hard`: the whole accepted range instead, with
strikes on corners and edges and up to 2000 m/s. `common`: compare the
parsed JSON without the top-level keys only B writes (for a baseline older
than a format addition); numbers keep their exact shortest form.
Prints each input that differs and a count; not part of CI."""
import hashlib, random, subprocess, sys
a, b, n, seed = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
hard = "hard" in sys.argv[5:]
common = "common" in sys.argv[5:]
import json
def canon(out, keys=None):
    if not out: return out, None
    d = json.loads(out)
    if keys is not None:
        d = {k: v for k, v in d.items() if k in keys}
    return json.dumps(d, sort_keys=True).encode(), set(d)

rng = random.Random(seed)
same = differ = ok = 0
for i in range(n):
    glass = rng.choice(["annealed", "tempered", "laminated"])
    if hard:
        w = 10 ** rng.uniform(-2, 1); h = w * 10 ** rng.uniform(-1, 1)
        h = min(max(h, 0.01), 100); t = 10 ** rng.uniform(-3.3, -1)
    else:
        w, h, t = rng.uniform(0.3, 3), rng.uniform(0.3, 3), rng.uniform(0.003, 0.012)
    strikes = []
    for _ in range(rng.randint(1, 3)):
        if hard and rng.random() < 0.5:
            x = rng.choice([0.0, w, rng.uniform(0, w), 1e-9, w - 1e-9])
            y = rng.choice([0.0, h, rng.uniform(0, h), 1e-9, h - 1e-9])
        else:
            x, y = rng.uniform(0.02 * w, 0.98 * w), rng.uniform(0.02 * h, 0.98 * h)
        v = rng.uniform(5, 2000) if hard else rng.uniform(5, 60)
        strikes.append(f"{x!r},{y!r},{v!r}")
    args = ["break", "--width", repr(w), "--height", repr(h), "--thickness", repr(t),
            "--glass", glass, "--seed", str(rng.randrange(2**32))]
    for s in strikes:
        args += ["--strike", s]
    outs = []
    keys = None
    for binary in (a, b):
        r = subprocess.run(["nice", "-n", "10", binary] + args, capture_output=True)
        body = r.stdout
        if common and r.returncode == 0:
            # Keys only the second binary writes (added since) are left out.
            body, found = canon(body, keys)
            keys = keys if keys is not None else found
        outs.append((r.returncode, hashlib.sha256(body).hexdigest(), r.stderr))
    ok += outs[0][0] == 0
    if outs[0] == outs[1]:
        same += 1
    else:
        differ += 1
        print("DIFFER", " ".join(args), outs[0][0], outs[1][0])
print(f"{same} identical, {differ} differ of {n} ({ok} succeeded, the rest refused as bad input by both)")
