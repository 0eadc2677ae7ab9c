"""Compare ways of refining the network online, each a study folder trained on the same tables.

    python benchmarks/refinement_methods.py --method "replay 2,000 (the study's)=study-a" \\
        --method "anchor 0.1=study-d" --out docs/study/refinement

Each folder is a ``tankarena study`` whose tables came from the first one (``--tables-from``), so the methods
differ only in what refinement does. For each method it prints and writes (``OUT/report.md``, ``OUT/refinement.png``):
the pooled greedy test win rates of the pretrained network, the last refined network and the best validation
checkpoint, with 95% Wilson intervals; the refined networks' gap to the pretrained ones (Newcombe's interval) and per
seed; and the greedy validation curve over refinement, mean of the seeds with a 95% t-interval.
"""

from __future__ import annotations

import argparse
import json
import shlex
import sys
from pathlib import Path

import numpy as np

from brains.study import StudyConfig, load_results
from brains.study_report import _fmt_gap, _pool, _rate_band, difference


def _method(text: str) -> tuple[str, Path]:
    label, sep, folder = text.rpartition("=")
    if not sep or not label:
        raise argparse.ArgumentTypeError(f"--method is LABEL=FOLDER, not {text!r}")
    return label, Path(folder)


def summarise(label: str, folder: Path) -> dict:
    """The figures of one method's study folder."""
    config = StudyConfig.from_dict(json.loads((folder / "study.json").read_text()))
    results = load_results(folder)
    seeds = [s for s in config.seeds if f"eval-{s}" in results]
    if not seeds:
        raise SystemExit(f"{folder}: no seed has been tested yet (no results/eval-S.json)")
    evals = [results[f"eval-{s}"] for s in seeds]
    rates = {key: _pool([e[key] for e in evals]) for key in ("lut", "nn_pretrained", "nn_refined", "nn_best")}
    per_seed = [100 * (e["nn_refined"]["wins"] / e["nn_refined"]["rounds"]
                       - e["nn_pretrained"]["wins"] / e["nn_pretrained"]["rounds"]) for e in evals]
    best_holds = sum(e["nn_best"]["wins"] >= e["nn_pretrained"]["wins"] for e in evals)
    curves = [results[f"nn-{s}"]["checkpoints"] for s in seeds]
    rounds = sorted({row["round"] for curve in curves for row in curve})
    table = np.array([[next((r["wins"] / r["rounds"] for r in curve if r["round"] == x), np.nan) for x in rounds]
                      for curve in curves])
    return {"label": label, "folder": folder, "config": config, "seeds": seeds, "rates": rates,
            "per_seed": per_seed, "best_holds": best_holds, "rounds": rounds, "curve": table,
            "best_rounds": [results[f"nn-{s}"]["best_round"] for s in seeds]}


def _settings(config: StudyConfig) -> str:
    text = (f"step {config.refine_learning_rate:g}, replay {config.replay:,}, target sync {config.target_sync}, "
            f"epsilon {config.nn_exploration[0]:g} -> {config.nn_exploration[1]:g}")
    return text + (f", anchor {config.anchor:g}" if config.anchor else "")


def report(methods: list[dict], command: str) -> str:
    first = methods[0]
    lines = ["# Refining the network online: methods compared on the same tables", "",
             f"Made by `{command}`. Each method is a `tankarena study` folder whose tables, their tests and the "
             "baselines came from one study (`--tables-from`): the same "
             f"{len(first['seeds'])} tables (seeds {', '.join(map(str, first['seeds']))}; "
             f"{first['config'].lut_rounds:,} LUT rounds each), pretrained into the same networks, refined "
             f"{first['config'].nn_rounds:,} rounds by each method. Test rounds: "
             f"{first['config'].final_rounds:,} greedy rounds per network against {first['config'].opponent}, "
             "the same battles for every network, pooled over the seeds with 95% Wilson intervals; gaps with "
             "Newcombe's interval (which treats the two rates as independent: conservative for these paired "
             "rounds).", "",
             f"The tables themselves win {first['rates']['lut'].text()}.", "",
             "| method | settings | pretrained | refined (last) | last - pretrained | per seed (points) | "
             "refined (best checkpoint) | best >= pretrained |",
             "|---|---|---|---|---|---|---|---|"]
    for m in methods:
        r = m["rates"]
        gap = difference(r["nn_refined"], r["nn_pretrained"])
        lines.append(f"| {m['label']} | {_settings(m['config'])} | {r['nn_pretrained'].text()} | "
                     f"{r['nn_refined'].text()} | {_fmt_gap(gap)} | "
                     f"{', '.join(f'{d:+.1f}' for d in m['per_seed'])} | {r['nn_best'].text()} | "
                     f"{m['best_holds']} of {len(m['seeds'])} |")
    lines += ["", "Verdicts (a gap whose interval holds 0 is not a difference these rounds can show):", ""]
    for m in methods:
        gap = difference(m["rates"]["nn_refined"], m["rates"]["nn_pretrained"])
        verdict = ("ends below" if gap[2] < 0 else "ends above" if gap[1] > 0 else "ends level with")
        lines.append(f"- {m['label']}: the last refined network {verdict} the pretrained one, {_fmt_gap(gap)}; "
                     f"against the tables {_fmt_gap(difference(m['rates']['nn_refined'], m['rates']['lut']))}.")
    base = methods[0]
    for m in methods[1:]:
        d = difference(m["rates"]["nn_refined"], base["rates"]["nn_refined"])
        lines.append(f"- {m['label']} against {base['label']}, last refined networks: {_fmt_gap(d)}.")
    lines += ["", "## Greedy validation during refinement", "",
              "Each point: the validation rounds of every seed's checkpoint (round 0: the pretrained network), mean "
              "of the seeds; the band is the 95% t-interval of that mean.", "", "![validation](refinement.png)", ""]
    return "\n".join(lines)


def plot(methods: list[dict], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(8, 4.5))
    for m in methods:
        mean, low, high = _rate_band(m["curve"])
        line, = ax.plot(m["rounds"], mean, marker="o", ms=3, label=m["label"])
        ax.fill_between(m["rounds"], low, high, color=line.get_color(), alpha=0.15)
    lut = methods[0]["rates"]["lut"].value
    ax.axhline(lut, color="grey", ls="--", lw=1, label=f"the tables' test win rate ({lut:.1%})")
    ax.set_xlabel("refinement rounds")
    ax.set_ylabel("greedy validation win rate")
    ax.set_title(f"Refinement against {methods[0]['config'].opponent}: mean of {len(methods[0]['seeds'])} seeds")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--method", type=_method, action="append", required=True,
                        help="LABEL=FOLDER of one method's study (the first is the one the others are compared to)")
    parser.add_argument("--out", type=Path, default=Path("refinement-report"))
    args = parser.parse_args()
    methods = [summarise(label, folder) for label, folder in args.method]
    if any(m["seeds"] != methods[0]["seeds"] for m in methods):
        raise SystemExit("the methods were tested on different seeds: finish their studies first")
    args.out.mkdir(parents=True, exist_ok=True)
    command = "python benchmarks/refinement_methods.py " + " ".join(shlex.quote(a) for a in sys.argv[1:])
    text = report(methods, command)
    (args.out / "report.md").write_text(text)
    plot(methods, args.out / "refinement.png")
    print(text.split("\n## ")[0])
    print(f"wrote {args.out / 'report.md'}, {args.out / 'refinement.png'}")


if __name__ == "__main__":
    main()
