"""Conditions and architectures from dicts (tooluse.condition_file): the
same checks as the files, the messages naming the dict's keys."""

from __future__ import annotations

import pytest

import tooluse

H1 = {"description": "H1 from a dict", "architecture": "hierarchy",
      "module_choice": "epsilon-prop", "epsilon": 0.1}
ONE_MODULE = {"description": "a flat module", "module": [
    {"name": "m", "input": "motor", "output": "hand"}]}


@pytest.fixture(autouse=True)
def cache(tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))


def files(folder):
    return {p.name: p.read_bytes() for p in folder.iterdir() if p.suffix == ".csv"}


def test_a_dict_runs_as_the_file_it_stands_for(tmp_path):
    a = tooluse.run(H1, 800, seed=1, out=tmp_path / "dict")
    b = tooluse.run("H1", 800, seed=1, out=tmp_path / "builtin")
    assert files(tmp_path / "dict") == files(tmp_path / "builtin")
    assert a.config["condition_fingerprint"] == b.config["condition_fingerprint"]
    assert a.config["condition"] == "dict"
    # The same dict is the same file (a resume compares config.json).
    assert tooluse.condition_file(H1) == tooluse.condition_file(dict(H1))
    named = tooluse.condition_file(H1, name="my-H1")
    assert named.name == "my-H1.toml" and named.read_text().startswith('description = ')


def test_an_architecture_may_be_a_dict_too(tmp_path):
    condition = {"description": "flat random goals on the hand", "goals": "random",
                 "architecture": ONE_MODULE, "learning": {"exploration_noise": 0.02}}
    path = tooluse.condition_file(condition, name="hand-goals", folder=tmp_path / "c")
    assert (tmp_path / "c" / "hand-goals.architecture.toml").exists()
    agent = tooluse.Agent(path, seed=1)
    assert agent.config["architecture"]["modules"][0]["output"] == "hand"
    assert agent.config["exploration_noise"] == 0.02
    assert tooluse.Agent(condition, seed=1).config["goals"] == "random"


@pytest.mark.parametrize("condition,message", [
    (dict(H1, module_choice="epsilon-prob"),
     "condition['module_choice']: unknown module choice 'epsilon-prob' (known: epsilon-prop, "
     "epsilon-greedy, random)"),
    (dict(H1, foo=1), "condition['foo']: unknown key"),
    (dict(H1, learning={"exploration_noise": -1}),
     "condition['learning']['exploration_noise']: must be in [0, 10]"),
    ({"goals": "random", "architecture": ONE_MODULE}, "condition: missing key 'description'"),
    ({"description": "x", "goals": "random",
      "architecture": {"description": "a", "module": [
          {"name": "m", "input": "motor", "output": "hund"}]}},
     "condition['architecture']['module'][0]: space 'hund': unknown sensory space 'hund'"),
    ({"description": "x", "goals": "random", "architecture": {"module": [
        {"name": "m", "input": "motor", "output": "hand"}]}},
     "condition['architecture']: missing key 'description'"),
])
def test_a_bad_dict_is_refused_naming_its_key(condition, message):
    with pytest.raises(tooluse.InputError) as e:
        tooluse.Agent(condition)
    assert str(e.value).startswith(message), str(e.value)


def test_what_a_file_cannot_hold_is_refused_before_it_is_written(tmp_path):
    with pytest.raises(tooluse.InputError, match=r"condition\['epsilon'\]: \{1, 2\} \(set\) is not"):
        tooluse.condition_file(dict(H1, epsilon={1, 2}))
    with pytest.raises(tooluse.InputError, match="expected a dict"):
        tooluse.condition_file(["H1"])
    with pytest.raises(tooluse.InputError, match="name='a b'"):
        tooluse.condition_file(H1, name="a b")
    (tmp_path / "c").mkdir()
    (tmp_path / "c" / "mine.toml").write_text("# a user's file\n")
    with pytest.raises(tooluse.InputError, match="exists with other contents"):
        tooluse.condition_file(H1, name="mine", folder=tmp_path / "c")
    assert (tmp_path / "c" / "mine.toml").read_text() == "# a user's file\n"


def test_texts_and_paths_are_written_as_given(tmp_path, monkeypatch):
    import tomllib
    odd = 'quote " backslash \\ tab \t del \x7f emoji \U0001F600 accent é'
    path = tooluse.condition_file(dict(H1, description=odd))
    assert tomllib.loads(path.read_text())["description"] == odd
    with pytest.raises(tooluse.InputError, match="lone surrogate"):
        tooluse.condition_file(dict(H1, description="a \ud800 b"))
    # A relative architecture path is the caller's, not the written file's folder.
    (tmp_path / "mine").mkdir()
    (tmp_path / "mine" / "arch.toml").write_text(
        'description = "one module"\n[[module]]\nname = "m"\ninput = "motor"\n'
        'output = "hand"\n')
    monkeypatch.chdir(tmp_path)
    agent = tooluse.Agent({"description": "x", "goals": "random",
                           "architecture": "mine/arch.toml"})
    assert agent.config["architecture"]["modules"][0]["name"] == "m"
