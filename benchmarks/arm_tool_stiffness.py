"""How stiff the table is under each tool: ``python benchmarks/arm_tool_stiffness.py``.

For each ``tool`` and table stiffness k (N/m) it runs one episode of the scripted controller
(``sb3_vic.scripted``, circle 0, seed 0) on ``KukaCircle-VariableGain-v0`` with the stiffness fixed,
and prints, after the first second: the median measured force over the tip's depth into the table
as a multiple of k (1: the table is as stiff as set), the mean force (N, target 5), the fraction of
time another link touches the table, and the mean depth (m).
"""

from __future__ import annotations

import numpy as np

from sb3_vic.scripted import run_episode

STIFFNESSES = (50.0, 100.0, 200.0, 500.0)  # N/m, across the paper's 50-500 N/m range


def main() -> None:
    print("| tool | k (N/m) | force / (k depth) | mean force (N) | other link on table | mean depth (cm) |")
    print("|---|---|---|---|---|---|")
    for tool in ("flange", "sphere"):
        for k in STIFFNESSES:
            _, infos = run_episode("sb3_vic/KukaCircle-VariableGain-v0", 0, {"tool": tool, "stiffness_range": (k, k)})
            after = infos[50:]  # the first second is the approach
            pressed = [i for i in after if i["in_contact"] and i["tip_height"] < -1e-3]
            ratio = np.median([i["ee_force"] / (-i["tip_height"] * k) for i in pressed]) if pressed else float("nan")
            print(f"| {tool} | {k:.0f} | {ratio:.2f} | {np.mean([i['ee_force'] for i in after]):.2f} | "
                  f"{np.mean([i['link_contact'] for i in after]):.0%} | "
                  f"{-100 * np.mean([i['tip_height'] for i in after]):.1f} |")


if __name__ == "__main__":
    main()
