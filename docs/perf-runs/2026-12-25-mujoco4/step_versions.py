"""Times one scripted set of pick-pulls on a drape scene with whichever MuJoCo is imported.

The same XML (`drape envs --mjcf ID`) and the same pulls in every MuJoCo version: a vertex is
grasped through its `grasp_<i>` connect equality, lifted 5 cm, carried, put down, released,
and the cloth left to settle, all in the model's own timestep (drape's -v4 settles in 8 ms
steps; this script does not, so its steps/s compare versions, not drape's pulls/s).

    python step_versions.py SCENE.xml [PULLS] [SEED]
prints one JSON line: the MuJoCo version, steps, seconds, steps/s, solver iterations per
step, contacts per step, and where the vertices end (to see whether the versions agree).
"""
import json
import sys
import time

import mujoco
import numpy as np

xml = open(sys.argv[1]).read()
pulls = int(sys.argv[2]) if len(sys.argv) > 2 else 20
seed = int(sys.argv[3]) if len(sys.argv) > 3 else 0
m = mujoco.MjModel.from_xml_string(xml)
d = mujoco.MjData(m)
name = "cloth" if mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, "cloth_0") >= 0 else "rope"
vertices = [
    i for i in range(10_000) if mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, f"{name}_{i}") >= 0
]
body = [mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, f"{name}_{i}") for i in vertices]
grasp = [mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_EQUALITY, f"grasp_{i}") for i in vertices]
rng = np.random.default_rng(seed)
steps = iterations = contacts = 0
elapsed = 0.0


def run(n, target=None, start=None):
    global steps, iterations, contacts, elapsed
    for k in range(n):
        if target is not None:
            d.mocap_pos[0] = start + (target - start) * (k + 1) / n
        t = time.perf_counter()
        mujoco.mj_step(m, d)
        elapsed += time.perf_counter() - t
        steps += 1
        iterations += int(d.solver_niter[0])
        contacts += d.ncon


mujoco.mj_forward(m, d)
run(100)  # the flat cloth comes to rest
for _ in range(pulls):
    v = int(rng.integers(len(vertices)))
    at = d.xpos[body[v]].copy()
    d.mocap_pos[0] = at
    d.eq_active[grasp[v]] = 1
    up = at + [0, 0, 0.05]
    run(20, up, at.copy())
    carry = up + [*rng.uniform(-0.1, 0.1, 2), 0]
    run(60, carry, up)
    down = carry - [0, 0, 0.045]
    run(20, down, carry)
    d.eq_active[grasp[v]] = 0
    run(80)
ends = np.array([d.xpos[b] for b in body])
print(
    json.dumps(
        {
            "mujoco": mujoco.__version__,
            "pulls": pulls,
            "steps": steps,
            "seconds": round(elapsed, 3),
            "steps_per_s": round(steps / elapsed, 1),
            "iterations_per_step": round(iterations / steps, 2),
            "contacts_per_step": round(contacts / steps, 1),
            "mean_vertex_xy": [round(float(x), 4) for x in ends[:, :2].mean(0)],
            "spread": round(float(ends[:, :2].std()), 4),
        }
    )
)
