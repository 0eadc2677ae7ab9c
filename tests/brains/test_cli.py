"""``tankarena train lut|nn`` and ``tankarena compare`` through typer's CliRunner, on tiny runs."""

from __future__ import annotations

from typer.testing import CliRunner

from brains.lut import LookupTableBrain
from brains.nn import QNetworkBrain
from tankarena.cli import app

runner = CliRunner()
FAST = ["--opponent", "SittingDuck", "--max-turns", "400", "--checkpoint-every", "3"]


def test_train_resume_pretrain_refine_and_compare(tmp_path) -> None:
    table, model, report = tmp_path / "t.npz", tmp_path / "m.pt", tmp_path / "report"
    result = runner.invoke(app, ["train", "lut", "--rounds", "4", "--seed", "1", "--out", str(table), *FAST])
    assert result.exit_code == 0, result.output
    result = runner.invoke(app, ["train", "lut", "--rounds", "6", "--seed", "1", "--out", str(table), "--resume",
                                 *FAST])
    assert result.exit_code == 0, result.output
    assert LookupTableBrain.load(table).rounds_trained == 6
    assert len((tmp_path / "t.csv").read_text().splitlines()) == 7

    result = runner.invoke(app, ["train", "nn", "--from-lut", str(table), "--rounds", "3", "--out", str(model),
                                 "--hidden-sizes", "4-5", "--learning-rates", "0.01", "--momenta", "0.9",
                                 "--epochs", "2", *FAST])
    assert result.exit_code == 0, result.output
    assert "cross-validation: " in result.output
    order = [result.output.index(text) for text in ("pretraining on", "pretraining (cross-validation",
                                                     "cross-validation: ", "train nn: 1/3 rounds", "train nn: 3/3")]
    assert order == sorted(order)  # said in the order the work happens: pretraining, then the rounds
    brain = QNetworkBrain.load(model)
    assert brain.rounds_trained == 3 and len(brain.pretraining["rows"]) == 2
    assert (tmp_path / "m.cv.csv").read_text().startswith("hidden,learning_rate,momentum")
    assert QNetworkBrain.load(tmp_path / "m.pretrained.pt").rounds_trained == 0
    before = model.read_bytes()
    result = runner.invoke(app, ["train", "nn", "--from-lut", str(table), "--rounds", "3", "--out", str(model)])
    assert result.exit_code != 0 and "exists" in result.output and "--resume" in result.output
    assert model.read_bytes() == before, "an existing model is kept"

    result = runner.invoke(app, ["compare", f"lut:{table}", f"nn:{model}", "--opponent", "SittingDuck",
                                 "--rounds", "3", "--seed", "2", "--report", str(report)])
    assert result.exit_code == 0, result.output
    assert "lut:t" in result.output and "nn:m" in result.output
    assert all(name in result.output for name in ("zero", "random", "towards", "away"))
    assert "gun: head-on, power 3 up to 300 px, else 2 (every bot)" in result.output
    rows = [line.split() for line in result.stdout.splitlines() if line.startswith(("lut:", "nn:", "zero"))]
    assert [row[0] for row in rows] == ["lut:t", "nn:m", "zero"] and all(row[1].endswith("/3") for row in rows)
    assert len({result.stdout.splitlines()[i].index("/3") for i, line in enumerate(result.stdout.splitlines())
                if "/3 " in line}) == 1  # the win counts sit in one column
    text = (report / "report.md").read_text()
    assert "95% Wilson interval" in text and "cumulative_reward.png" in text and "cv_rms_nn_m.png" in text
    assert {p.name for p in report.glob("*.png")} >= {"cumulative_reward.png", "win_rate.png", "td_error.png"}


def test_errors_for_people(tmp_path) -> None:
    result = runner.invoke(app, ["train", "lut", "--rounds", "2", "--opponent", "NoSuchBot",
                                 "--out", str(tmp_path / "t.npz")])
    assert result.exit_code == 2 and "unknown bot 'NoSuchBot'" in result.output
    result = runner.invoke(app, ["train", "nn", "--from-lut", str(tmp_path / "missing.npz")])
    assert result.exit_code == 2 and "no table file" in result.output
    (tmp_path / "model.pt").write_text("junk")
    result = runner.invoke(app, ["compare", f"nn:{tmp_path / 'model.pt'}", "--rounds", "1"])
    assert result.exit_code == 2 and "not a tankarena model" in result.output
    result = runner.invoke(app, ["train", "lut", "--algorithm", "td-lambda", "--out", str(tmp_path / "t.npz")])
    assert result.exit_code == 2 and "'q-learning' or 'sarsa'" in result.output
    result = runner.invoke(app, ["train", "lut", "--step-exponent", "1.5", "--out", str(tmp_path / "t.npz")])
    assert result.exit_code == 2 and "step exponent omega must be in [0, 1]" in result.output
    result = runner.invoke(app, ["study", "--lut-step-exponent", "-1", "--out", str(tmp_path / "s")])
    assert result.exit_code == 2 and "step exponent omega must be in [0, 1]" in result.output
    assert not (tmp_path / "s").exists(), "a refused study leaves nothing behind"


def test_a_missing_extra_is_named_in_one_line(tmp_path) -> None:
    import subprocess
    import sys

    code = ("import sys; sys.modules['torch'] = None\n"
            "from tankarena.cli import main; sys.argv = ['tankarena'] + sys.argv[1:]; main()")
    for args, message in ((["train", "nn", "--from-lut", str(tmp_path / "t.npz")], "train nn needs torch"),
                          (["study", "--out", str(tmp_path / "s")], "study needs torch")):
        result = subprocess.run([sys.executable, "-W", "ignore", "-c", code, *args], capture_output=True, text=True)
        assert result.returncode == 2, result.stderr
        assert f"{message}: pip install 'tankarena[learn]'" in result.stderr
        assert "Traceback" not in result.stderr
