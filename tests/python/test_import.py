"""mapfkc.import_plan against `mapfkc convert --import`: every importer
gives the plan bytes the CLI writes, "auto" picks what the CLI picks, and
bad input raises the CLI's message."""
import pytest

import mapfkc
from conftest import DATA, cli_error

F = DATA / "import"
V = DATA / "validator"

# kind, file, keywords of import_plan, the same as CLI flags.
CASES = [
    ("lacam", V / "lacam_small.txt", {"map": V / "small.map", "dt": 0.5}),
    ("lacam", F / "lacam_oriented.txt", {"map": F / "lorr.map"}),
    ("lorr", F / "lorr_2023.json", {"map": F / "lorr.map"}),
    ("lorr", F / "lorr_2024.json", {"map": F / "lorr.map", "lorr_paths": "planner"}),
    ("lorr", F / "lorr_2026.json", {"map": F / "lorr.map", "dt": 2.0}),
    ("lorr", F / "lorr_mapf.json", {"map": F / "lorr.map"}),
    ("tracker", F / "tracker.txt", {"map": F / "lorr.map", "scen": F / "lorr-even-1.scen"}),
    ("tracker", F / "tracker.csv", {"map": F / "lorr.map", "scen": F / "lorr-even-1.scen"}),
    ("libmrp", F / "libmrp" / "schedule.yaml", {"map": F / "libmrp" / "input.yaml"}),
    ("ccbs", F / "ccbs" / "log.xml", {}),
    ("ccbs", F / "ccbs" / "kinematic.xml", {"map": F / "import_grid.map"}),
    ("aasipp", F / "aasipp" / "log.xml", {}),
    ("eecbs", F / "eecbs" / "paths.txt", {"map": F / "import_grid.map"}),
]


def flags(keywords):
    out = []
    for key, value in keywords.items():
        out += ["--" + key.replace("_", "-"), value]
    return out


def test_every_importer_is_covered():
    assert sorted({kind for kind, _, _ in CASES}) == sorted(mapfkc.import_formats())


@pytest.mark.parametrize("kind, path, keywords", CASES, ids=[f"{k}-{p.name}" for k, p, _ in CASES])
def test_import_gives_the_plan_convert_writes(tmp_path, cli, kind, path, keywords):
    run = cli("convert", "--import", kind, path, *flags(keywords), "-o", tmp_path / "cli.json")
    assert run.exit_code == 0, run.err
    plan = mapfkc.import_plan(kind, path, **keywords)
    plan.write(tmp_path / "py.json")
    assert (tmp_path / "py.json").read_bytes() == (tmp_path / "cli.json").read_bytes()
    # The verdict under the plan's own model, as `mapfkc validate --import` gives it.
    judged = cli("validate", "--import", kind, path, *flags(keywords))
    report = mapfkc.validate(plan)
    assert report.text() == judged.out
    assert judged.exit_code == (0 if report.valid else 1)


@pytest.mark.parametrize("kind, path, keywords", CASES, ids=[f"{k}-{p.name}" for k, p, _ in CASES])
def test_auto_recognises_what_the_cli_recognises(cli, kind, path, keywords):
    run = cli("validate", "--import", "auto", path, *flags(keywords))
    assert f"as {kind}" in run.err
    assert mapfkc.detect_format(path) == kind
    assert mapfkc.import_plan("auto", path, **keywords).to_json() == mapfkc.import_plan(kind, path, **keywords).to_json()


@pytest.mark.parametrize(
    "args, keywords",
    [
        (["validate", "--import", "lacam", F / "lacam_oriented.txt"], {"kind": "lacam", "path": F / "lacam_oriented.txt"}),
        (
            ["validate", "--import", "tracker", F / "tracker.txt", "--map", F / "lorr.map"],
            {"kind": "tracker", "path": F / "tracker.txt", "map": F / "lorr.map"},
        ),
        (["validate", "--import", "auto", F / "lorr.map", "--map", F / "lorr.map"], {"kind": "auto", "path": F / "lorr.map", "map": F / "lorr.map"}),
        (
            ["validate", "--import", "lacam", V / "lacam_small.txt", "--map", V / "small.map", "--dt", "1e308"],
            {"kind": "lacam", "path": V / "lacam_small.txt", "map": V / "small.map", "dt": 1e308},
        ),
    ],
    ids=["no-map", "no-scen", "auto-none", "dt-too-long"],
)
def test_bad_imports_raise_the_cli_message(cli, args, keywords):
    expected = cli_error(cli(*args))
    with pytest.raises(mapfkc.InputError) as error:
        mapfkc.import_plan(**keywords)
    message = str(error.value)
    # The CLI names its flags (--dt, --map FILE), Python its keywords (dt, map=FILE).
    as_keywords = expected
    for flag in ("map", "scen"):
        as_keywords = as_keywords.replace(f"--{flag} FILE", f"{flag}=FILE").replace(f"--{flag}: ", f"{flag}: ")
    as_keywords = as_keywords.replace("--dt", "dt")
    assert message == as_keywords, (message, expected)
    assert "--" not in message.split(": ")[0]


def test_lacam_map_file_is_the_map_without_map_and_a_mismatch_warns(tmp_path, cli):
    # The header's map_file= names small.map beside the solution.
    plan = mapfkc.import_plan("lacam", V / "lacam_small.txt")
    assert plan.map_file == (V / "small.map").resolve()
    assert plan.to_json() == mapfkc.import_plan("lacam", V / "lacam_small.txt", map=V / "small.map").to_json()
    other = tmp_path / "other.map"
    other.write_bytes((V / "small.map").read_bytes())
    with pytest.warns(UserWarning, match=r"names map_file=small.map, the map given is .*other.map: the plan may not be of this map"):
        mapfkc.import_plan("lacam", V / "lacam_small.txt", map=other)
    # The CLI says the same on stderr.
    warned = cli("validate", "--import", "lacam", V / "lacam_small.txt", "--map", other)
    assert "mapfkc: warning: " in warned.err and "the plan may not be of this map" in warned.err


def test_an_unknown_kind_and_a_stray_keyword_are_refused():
    with pytest.raises(mapfkc.InputError, match="^kind: "):
        mapfkc.import_plan("nonsense", V / "lacam_small.txt")
    with pytest.raises(mapfkc.InputError, match='^scen: only for kind "tracker"'):
        mapfkc.import_plan("lacam", V / "lacam_small.txt", map=V / "small.map", scen=F / "lorr-even-1.scen")
