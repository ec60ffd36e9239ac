"""granpipe.Scenario against the CLI: the same keys, the same TOML, the same messages."""

import pickle

import pytest

from conftest import cli, cli_error, granpipe


def test_scenarios_are_the_builtins_of_the_cli():
    listed = cli("scenarios").stdout
    names = granpipe.scenarios()
    assert "poschel1992" in names and "poschel1992-gauss" in names
    for name, description in names.items():
        assert name in listed and description
    assert len(names) == len([l for l in listed.splitlines() if l.strip()])


def test_to_toml_is_what_granpipe_config_prints():
    s = granpipe.scenario("poschel1992")
    assert s.to_toml() == cli("config", "poschel1992").stdout


def test_every_key_is_an_attribute_of_its_table(tmp_path):
    s = granpipe.scenario("poschel1992-gauss")
    keys = granpipe.Scenario.keys()
    toml = s.to_toml()
    for dotted in keys:
        table, key = dotted.split(".")
        assert key in dir(getattr(s, table))
        assert getattr(getattr(s, table), key) == s.get(dotted)
        assert f"\n{key} = " in toml
        assert granpipe.Scenario.describe(dotted)
    # Every key of a scenario file is one of them (the TOML has no others).
    written = [line.split(" = ")[0] for line in toml.splitlines()
               if " = " in line and not line.startswith("#")]
    assert len(written) == len(keys)
    assert s.grains.distribution == "gaussian"
    assert isinstance(s.grains.count, int) and isinstance(s.contact.mu, float)
    assert isinstance(s.output.figures, bool)


def test_set_and_attributes_change_the_scenario_as_the_cli_does(tmp_path):
    s = granpipe.scenario("poschel1992")
    s.grains.count = 300
    s.set("contact.mu", 0.3)
    s.set({"grains.distribution": "gaussian", "scenario.seed": 7})
    s.pipe.length_m = s.pipe.length_m  # a no-op assignment passes validation
    want = cli("config", "poschel1992", "--set", "grains.count=300", "--set", "contact.mu=0.3",
               "--set", 'grains.distribution="gaussian"', "--seed", "7").stdout
    assert s.to_toml() == want
    path = tmp_path / "s.toml"
    s.save(path)
    assert granpipe.load_scenario(str(path)) == s
    assert pickle.loads(pickle.dumps(s)) == s
    c = s.copy()
    c.grains.count = 200
    assert s.grains.count == 300 and c.grains.count == 200


@pytest.mark.parametrize("key, value, text", [
    ("grains.cout", 300, "grains.cout=300"),                 # an unknown key
    ("integration.dt_s", -1e-5, "integration.dt_s=-1e-05"),  # a value out of range
    ("grains.count", 2.5, "grains.count=2.5"),               # a wrong type
    ("grains.distribution", "gausian", 'grains.distribution="gausian"'),  # an enum
    ("grains.count", 10**7, "grains.count=10000000"),        # more grains than fit
])
def test_set_refuses_with_the_message_of_the_cli(key, value, text):
    s = granpipe.scenario("poschel1992")
    before = s.to_toml()
    want = cli_error("config", "poschel1992", "--set", text)
    with pytest.raises(granpipe.InputError) as e:
        s.set(key, value)
    assert str(e.value) == want
    assert isinstance(e.value, ValueError)
    table, leaf = key.split(".")
    with pytest.raises(granpipe.InputError) as e:
        setattr(getattr(s, table), leaf, value)
    assert str(e.value) == want
    assert s.to_toml() == before  # unchanged


def test_reading_an_unknown_key_names_the_closest():
    s = granpipe.scenario("poschel1992")
    with pytest.raises(AttributeError, match="did you mean 'count'"):
        s.grains.cout
    with pytest.raises(TypeError):
        s.set("grains.count", [300])


def test_load_scenario_reports_file_and_line(tmp_path):
    path = tmp_path / "bad.toml"
    path.write_text("[grains]\ncount = 300\ncout = 3\n")
    want = cli_error("run", str(path))
    with pytest.raises(granpipe.InputError) as e:
        granpipe.load_scenario(str(path))
    assert str(e.value) == want
    assert f"{path}:3" in want
