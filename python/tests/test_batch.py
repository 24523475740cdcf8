"""python3 -m htloops.batch on a 2-worker local Dask cluster (loopback): the shared small
good meshes and the bad ones mixed, against single runs of the CLI; the skip on a re-run;
crashing, hanging and out-of-memory meshes."""

import csv
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

import htloops
from conftest import BAD, BAD_KINDS, BINARY, GOOD, HERE, SMALL_GOOD, loop_tuples, run_cli

pytest.importorskip("distributed")


def batch(*args):
    """Runs the batch command as a user would; returns (exit code, stdout, stderr)."""
    p = subprocess.run([sys.executable, "-m", "htloops.batch", *map(str, args)],
                       capture_output=True, text=True, timeout=1800)
    return p.returncode, p.stdout, p.stderr


def summary(out_dir):
    with open(Path(out_dir) / "summary.csv", newline="") as f:
        return {row["file"]: row for row in csv.DictReader(f)}


@pytest.fixture(scope="module")
def mixed(tmp_path_factory):
    """One batch over the small good meshes (files and a glob) and the bad folder."""
    if not GOOD.is_dir():
        pytest.skip("no shared data")
    out = tmp_path_factory.mktemp("batch")
    inputs = [GOOD / SMALL_GOOD[0], GOOD / SMALL_GOOD[1], str(GOOD / "*.off"),
              GOOD / "trimesh__fixed_top.ply", GOOD / "c3dtm__rocker-arm.obj", BAD]
    code, stdout, stderr = batch(*inputs, "-o", out / "run", "--workers", 2, "--timeout", 900)
    assert code == 1, stderr  # the bad meshes failed
    return out, stdout, stderr


def test_the_summary_has_every_mesh_once(mixed):
    out, stdout, stderr = mixed
    rows = summary(out / "run")
    expected = {str(GOOD / n) for n in SMALL_GOOD} | {str(BAD / n) for n in BAD_KINDS}
    assert set(rows) == expected
    with open(out / "run" / "summary.csv") as f:
        assert f.readline().strip() == ("file,vertices,faces,components,genus,handles,tunnels,"
                                        "handle_length,tunnel_length,engine,repair,options,report,seconds,"
                                        "peak_memory_mb,status,error_kind,error_message")
    assert f"{len(expected)}/{len(expected)} meshes" in stderr  # the progress bar's last state
    assert f"{len(SMALL_GOOD)} ok, {len(BAD_KINDS)} failed" in stdout


def test_good_rows_and_reports_equal_single_runs(mixed, tmp_path):
    out, _, _ = mixed
    rows = summary(out / "run")
    for name in SMALL_GOOD:
        row = rows[str(GOOD / name)]
        cli = run_cli(GOOD / name, tmp_path)
        assert cli.code == 0, cli.err
        comps = cli.report["components"]
        assert row["status"] == "ok" and row["error_kind"] == "" and row["error_message"] == ""
        assert int(row["faces"]) == cli.report["mesh"]["triangles"]
        assert int(row["vertices"]) == cli.report["mesh"]["vertices"]
        assert row["engine"] == cli.report["tool"]["engine"] == "linking"
        assert row["report"] == name + ".json" and row["options"] == "--threads 1"
        assert int(row["components"]) == len(comps)
        assert int(row["genus"]) == cli.report["genus"]
        assert int(row["handles"]) == sum(c["handles"] for c in comps) == int(row["genus"])
        assert int(row["tunnels"]) == sum(c["tunnels"] for c in comps)
        # The summary is for reading: 6 significant digits (the report has every digit, and
        # its loops are compared below).
        assert row["handle_length"] == f"{sum(c['handle_length'] for c in comps):.6g}"
        assert row["tunnel_length"] == f"{sum(c['tunnel_length'] for c in comps):.6g}"
        assert float(row["seconds"]) > 0 and float(row["peak_memory_mb"]) > 0
        report = json.loads((out / "run" / (name + ".json")).read_text())
        assert loop_tuples(report["loops"]) == loop_tuples(cli.report["loops"])


def test_bad_rows_carry_the_cli_error(mixed, tmp_path):
    out, _, _ = mixed
    rows = summary(out / "run")
    for name, kind in BAD_KINDS.items():
        row = rows[str(BAD / name)]
        cli = run_cli(BAD / name, tmp_path)
        assert row["status"] == "failed"
        assert row["error_kind"] == kind
        assert htloops.ERROR_KINDS[kind] == cli.code
        # the CLI's line, with its hint at --repair: the batch takes --repair too
        assert "htloops: " + row["error_message"] + "\n" == cli.err
        assert not (out / "run" / (name + ".json")).exists()


def test_a_second_run_skips_finished_meshes(mixed):
    out, _, _ = mixed
    run = out / "run"
    extra = out / "extra.obj"  # a mesh the first run did not have
    shutil.copy(GOOD / "igltests__TinyTorus.obj", extra)
    before = {p.name: p.stat().st_mtime_ns for p in run.glob("*.json")}
    first = summary(run)
    code, stdout, stderr = batch(*first, extra, "-o", run, "--workers", 2)
    assert code == 1, stderr  # the bad meshes of the first run are still failed
    after = {p.name: p.stat().st_mtime_ns for p in run.glob("*.json")}
    assert {k: after[k] for k in before} == before  # nothing redone
    rows = summary(run)
    assert set(rows) == set(first) | {str(extra)}
    for path, row in first.items():
        assert rows[path] == row
    assert rows[str(extra)]["status"] == "ok" and rows[str(extra)]["genus"] == "1"
    assert f"{len(first)} skipped" in stdout
    failed = sum(r["status"] != "ok" for r in rows.values())
    assert f"{failed} failed)" in stderr.splitlines()[-1]  # the bar ends as the summary
    assert f"{failed} failed" in stdout


def test_crashing_and_hanging_meshes_are_recorded(tmp_path):
    inputs = tmp_path / "in"
    inputs.mkdir()
    for name in ("crash.obj", "hang.obj", "fine.obj"):
        shutil.copy(GOOD / "igltests__TinyTorus.obj", inputs / name)
    runner = f"{sys.executable} {HERE / 'fake_one.py'}"
    # The timeout: long enough for fine.obj on a loaded machine; hang.obj never answers.
    code, stdout, stderr = batch(inputs, "-o", tmp_path / "out", "--workers", 2, "--timeout", 30,
                                 "--runner", runner)
    assert code == 1, stderr
    rows = {Path(k).name: v for k, v in summary(tmp_path / "out").items()}
    assert rows["crash.obj"]["status"] == "failed" and rows["crash.obj"]["error_kind"] == "crash"
    assert "SIGABRT" in rows["crash.obj"]["error_message"]
    assert rows["hang.obj"]["status"] == "failed" and rows["hang.obj"]["error_kind"] == "timeout"
    assert rows["fine.obj"]["status"] == "ok" and rows["fine.obj"]["genus"] == "1"
    # --retry-failed runs them again (and they fail again); ok ones stay skipped.
    code, stdout, stderr = batch(inputs, "-o", tmp_path / "out", "--workers", 1, "--timeout", 30,
                                 "--runner", runner, "--retry-failed")
    assert code == 1, stderr
    assert "1 skipped" in stdout


def test_a_mesh_over_its_memory_limit_fails_as_memory(shared, tmp_path):
    out = tmp_path / "kitten.json"
    p = subprocess.run([sys.executable, "-m", "htloops._one", str(GOOD / "avax__Kitten.off"),
                        str(out), "--memory-limit", str(20 * 2 ** 20)], capture_output=True, text=True)
    record = json.loads(p.stdout.strip().splitlines()[-1])
    assert p.returncode != 0
    assert record["status"] == "failed" and record["error_kind"] == "memory", p.stderr
    assert not out.exists()
    p = subprocess.run([sys.executable, "-m", "htloops._one", str(GOOD / "avax__Kitten.off"),
                        str(out), "--memory-limit", str(4 * 2 ** 30)], capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    assert json.loads(out.read_text())["genus"] == 1


def test_an_existing_cluster_by_scheduler_address(shared, tmp_path):
    """--scheduler: a dask-scheduler and a dask-worker started apart, as on other machines."""
    env = dict(os.environ)
    address_file = tmp_path / "scheduler.json"
    procs = [subprocess.Popen(["dask-scheduler", "--host", "127.0.0.1", "--port", "0",
                               "--no-dashboard", "--scheduler-file", str(address_file)],
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=env)]
    try:
        procs.append(subprocess.Popen(["dask-worker", "--scheduler-file", str(address_file),
                                       "--host", "127.0.0.1", "--nworkers", "1", "--nthreads", "1",
                                       "--no-dashboard"],
                                      stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=env))
        from distributed import Client
        with Client(scheduler_file=str(address_file), timeout=120) as client:
            client.wait_for_workers(1, timeout=120)
            address = client.scheduler.address
        code, stdout, stderr = batch(GOOD / "cfwen__eight.off", BAD / "gamer__klein.off",
                                     "-o", tmp_path / "out", "--scheduler", address)
        assert code == 1, stderr  # klein failed
        rows = summary(tmp_path / "out")
        assert rows[str(GOOD / "cfwen__eight.off")]["genus"] == "2"
        assert rows[str(BAD / "gamer__klein.off")]["error_kind"] == "non-orientable"
    finally:
        for p in reversed(procs):
            p.terminate()
            p.wait(timeout=60)


def test_what_the_batch_can_be_trusted_with(shared, tmp_path):
    """A changed option runs the mesh again; folders are searched with their subfolders; an
    input that names nothing is a failed row, not the end of the batch; all ok is exit 0."""
    inputs = tmp_path / "in"
    (inputs / "deeper").mkdir(parents=True)
    shutil.copy(GOOD / "cfwen__eight.off", inputs / "eight.off")
    shutil.copy(GOOD / "igltests__TinyTorus.obj", inputs / "deeper" / "torus.obj")
    out = tmp_path / "out"
    code, stdout, stderr = batch(inputs, "-o", out, "--workers", 1, "--timeout", "none")
    assert code == 0, stderr
    rows = {Path(k).name: v for k, v in summary(out).items()}
    assert set(rows) == {"eight.off", "torus.obj"}
    assert rows["torus.obj"]["genus"] == "1" and rows["eight.off"]["engine"] == "linking"
    # Another engine is another run: not skipped, and its row and report say hantun.
    code, stdout, stderr = batch(inputs / "eight.off", "-o", out, "--workers", 1, "--engine", "hantun")
    assert code == 0, stderr
    assert "0 skipped" in stdout
    row = summary(out)[str(inputs / "eight.off")]
    assert row["engine"] == "hantun" and row["options"] == "--engine hantun --threads 1"
    assert json.loads((out / row["report"]).read_text())["tool"]["engine"] == "hantun"
    # The same again is skipped.
    code, stdout, stderr = batch(inputs / "eight.off", "-o", out, "--workers", 1, "--engine", "hantun")
    assert code == 0 and "1 skipped" in stdout, stderr
    # A missing input: its own failed row, the rest still runs, exit 1.
    code, stdout, stderr = batch(inputs / "deeper", tmp_path / "nothing.off", "-o", out, "--workers", 1)
    assert code == 1, stderr
    rows = summary(out)
    assert rows[str(tmp_path / "nothing.off")]["status"] == "failed"
    assert rows[str(tmp_path / "nothing.off")]["error_kind"] == "unreadable"
    assert "no such file" in rows[str(tmp_path / "nothing.off")]["error_message"]
    assert rows[str(inputs / "deeper" / "torus.obj")]["status"] == "ok"


def test_repair_and_the_loops_options_pass_through(shared, tmp_path):
    """--repair (and every option of `htloops loops`) means what it means there: the row
    says what repair did, the report is the CLI's with --repair, and a changed option is
    another run."""
    hole = BAD / "cfwen__eight.hole.off"
    out = tmp_path / "out"
    code, _, stderr = batch(hole, "-o", out, "--workers", 1)
    assert code == 1
    row = summary(out)[str(hole)]
    assert row["status"] == "failed" and row["error_message"].endswith("; --repair may fix this")
    code, stdout, stderr = batch(hole, "-o", out, "--workers", 1, "--repair", "--min-genus", 1)
    assert code == 0, stderr
    assert "0 skipped" in stdout  # new options: not the failed run of before
    row = summary(out)[str(hole)]
    assert row["status"] == "ok" and row["genus"] == "2"
    assert row["repair"] == "holes_filled 1, hole_faces_added 6, hole_vertices_added 1"
    assert row["options"] == "--min-genus 1 --repair --threads 1"
    report = json.loads((out / row["report"]).read_text())
    cli = tmp_path / "cli.json"
    subprocess.run([str(BINARY), "loops", str(hole), "--repair", "--min-genus", "1", "-q",
                    "--json", str(cli)], check=True)
    expected = json.loads(cli.read_text())
    for key in ("repair", "genus", "loops", "reported"):
        assert report[key] == expected[key], key
    # --no-shorten is the CLI's flag for shorten=False; the loops are then the CLI's too.
    code, _, stderr = batch(GOOD / "cfwen__eight.off", "-o", out, "--workers", 1, "--no-shorten")
    assert code == 0, stderr
    row = summary(out)[str(GOOD / "cfwen__eight.off")]
    assert row["options"] == "--no-shorten --threads 1"
    subprocess.run([str(BINARY), "loops", str(GOOD / "cfwen__eight.off"), "--no-shorten", "-q",
                    "--json", str(cli)], check=True)
    assert json.loads((out / row["report"]).read_text())["loops"] == json.loads(cli.read_text())["loops"]
    # A value the option table does not allow is refused before anything runs.
    code, _, stderr = batch(hole, "-o", out, "--engine", "fast")
    assert code == 2 and "--engine" in stderr
    # ... and so is one the library refuses: once, before any mesh runs.
    code, _, stderr = batch(hole, "-o", tmp_path / "never", "--tetgen-timeout", "-1")
    assert code == 2 and "tetgen_timeout must be" in stderr and not (tmp_path / "never").exists(), stderr


def test_the_timeout_is_seconds_or_none(tmp_path):
    for bad in ("0", "-1", "inf", "soon"):
        code, _, stderr = batch(GOOD / "cfwen__eight.off", "-o", tmp_path, "--timeout", bad)
        assert code == 2 and "--timeout" in stderr, (bad, stderr)
