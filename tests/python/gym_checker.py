"""A port of gymnasium's environment checker (gymnasium.utils.env_checker.check_env
and the passive checks it runs), for the tests of tooluse.gym where gymnasium
is not installed. Each check raises AssertionError saying what is wrong.

What it checks, as gymnasium does:
- the spaces: Box or Dict, float dtype, shape and bounds well-formed (low <=
  high, of the space's shape and dtype), an action Box bounded;
- reset: its signature takes seed and options (keyword, default None);
  it returns (obs, info), obs in observation_space with its dtype, info a dict;
  reset(options={}) works;
- seeding: reset(seed=s) seeds np_random; the same seed gives the same obs
  and the same generator state; reset() without a seed does not reseed it;
  another seed gives another generator state;
- step: returns a 5-tuple (obs in the space, a float reward, bool
  terminated and truncated, a dict info); from the same seed and action, two
  steps give the same results (step determinism) and generator state;
- action_space.sample() is deterministic after action_space.seed(s) and
  lies in the space;
- render: render_mode in metadata["render_modes"], and for rgb_array an
  (H, W, 3) uint8 array;
- close: close() works, twice.
"""

from __future__ import annotations

import copy
import inspect
from typing import Any

import numpy as np


def data_equivalence(a: Any, b: Any) -> bool:
    """gymnasium.utils.env_checker.data_equivalence: equal types and values,
    arrays by dtype, shape and content (NaN equal to NaN)."""
    if type(a) is not type(b):
        return False
    if isinstance(a, dict):
        return a.keys() == b.keys() and all(data_equivalence(a[k], b[k]) for k in a)
    if isinstance(a, (tuple, list)):
        return len(a) == len(b) and all(data_equivalence(x, y) for x, y in zip(a, b))
    if isinstance(a, np.ndarray):
        return (a.shape == b.shape and a.dtype == b.dtype
                and bool(np.all((a == b) | (np.isnan(a) & np.isnan(b)) if a.dtype.kind == "f"
                                else a == b)))
    return bool(a == b)


def _is_box(space: Any) -> bool:
    return hasattr(space, "low") and hasattr(space, "high") and hasattr(space, "shape")


def _is_dict(space: Any) -> bool:
    return hasattr(space, "spaces") and isinstance(space.spaces, dict)


def check_space(space: Any, what: str, action: bool = False) -> None:
    assert hasattr(space, "sample") and hasattr(space, "contains") and hasattr(space, "seed"), \
        f"{what}: not a space (sample, contains, seed)"
    if _is_dict(space):
        assert not action, f"{what}: an action space of this checker is a Box"
        assert space.spaces, f"{what}: an empty Dict"
        for key, sub in space.spaces.items():
            check_space(sub, f"{what}[{key!r}]")
        return
    assert _is_box(space), f"{what}: neither a Box nor a Dict"
    shape = space.shape
    assert isinstance(shape, tuple) and all(isinstance(n, int) and n > 0 for n in shape), \
        f"{what}: shape {shape!r}"
    assert np.dtype(space.dtype).kind == "f", f"{what}: dtype {space.dtype} is not floating"
    for bound in ("low", "high"):
        b = getattr(space, bound)
        assert isinstance(b, np.ndarray), f"{what}.{bound}: not an array"
        assert b.shape == shape, f"{what}.{bound}: shape {b.shape}, the space's {shape}"
        assert b.dtype == space.dtype, f"{what}.{bound}: dtype {b.dtype}, the space's {space.dtype}"
        assert not np.isnan(b).any(), f"{what}.{bound}: NaN"
    assert (space.low <= space.high).all(), f"{what}: low > high somewhere"
    if action:
        # gymnasium warns on an unbounded action space and on one that is
        # not symmetric and normalised; these environments are [-1, 1].
        assert np.isfinite(space.low).all() and np.isfinite(space.high).all(), \
            f"{what}: unbounded"
        assert (space.low == -1).all() and (space.high == 1).all(), \
            f"{what}: not normalised to [-1, 1]"
    # Samples lie in the space and have its dtype and shape.
    for _ in range(5 if _is_box(space) else 0):
        x = space.sample()
        assert isinstance(x, np.ndarray) and x.dtype == space.dtype and x.shape == shape, \
            f"{what}.sample(): {x!r}"
        assert space.contains(x), f"{what}: its own sample is not in it"


def check_obs(obs: Any, space: Any, method: str) -> None:
    if _is_dict(space):
        assert isinstance(obs, dict), f"{method}: obs is {type(obs).__name__}, not a dict"
        assert set(obs) == set(space.spaces), f"{method}: keys {sorted(obs)}"
        for k, sub in space.spaces.items():
            check_obs(obs[k], sub, f"{method}[{k!r}]")
        return
    assert isinstance(obs, np.ndarray), f"{method}: obs is {type(obs).__name__}, not an array"
    assert obs.dtype == space.dtype, f"{method}: obs dtype {obs.dtype}, the space's {space.dtype}"
    assert obs.shape == space.shape, f"{method}: obs shape {obs.shape}, the space's {space.shape}"
    assert np.isfinite(obs).all(), f"{method}: obs not finite"
    assert space.contains(obs), (
        f"{method}: obs not in the observation space "
        f"(below: {np.flatnonzero(obs < space.low)}, above: {np.flatnonzero(obs > space.high)})")


def check_reset_signature(env: Any) -> None:
    sig = inspect.signature(env.reset)
    for name in ("seed", "options"):
        assert name in sig.parameters, f"reset() takes no {name!r}"
        p = sig.parameters[name]
        assert p.default is None, f"reset({name}=...) defaults to {p.default!r}, not None"


def check_reset_return_type(env: Any) -> None:
    result = env.reset()
    assert isinstance(result, tuple) and len(result) == 2, \
        f"reset() returned {type(result).__name__}, not (obs, info)"
    obs, info = result
    check_obs(obs, env.observation_space, "reset()")
    assert isinstance(info, dict), f"reset(): info is {type(info).__name__}"
    obs, info = env.reset(options={})
    check_obs(obs, env.observation_space, "reset(options={})")


def _rng_state(env: Any) -> dict:
    return env.unwrapped.np_random.bit_generator.state


def check_reset_seed_determinism(env: Any) -> None:
    obs1, _ = env.reset(seed=123)
    check_obs(obs1, env.observation_space, "reset(seed=123)")
    assert env.unwrapped._np_random is not None, "reset(seed=...) did not seed np_random"
    seeded = copy.deepcopy(_rng_state(env))
    obs2, _ = env.reset(seed=123)
    assert data_equivalence(obs1, obs2), "reset(seed=123) twice gave two observations"
    assert _rng_state(env) == seeded, "reset(seed=123) twice gave two np_random states"
    env.unwrapped.np_random.random()  # moves the generator on: reset() must not rewind it
    obs3, _ = env.reset()
    check_obs(obs3, env.observation_space, "reset()")
    assert _rng_state(env) != seeded, "reset() without a seed re-seeded np_random"
    env.reset(seed=456)
    assert _rng_state(env) != seeded, "reset(seed=456) left the generator of seed 123"


def check_step_determinism(env: Any, seed: int = 123) -> None:
    env.action_space.seed(seed)
    action = env.action_space.sample()
    env.reset(seed=seed)
    first = env.step(action)
    state = copy.deepcopy(_rng_state(env))
    env.reset(seed=seed)
    second = env.step(action)
    check_step_result(env, first, "step()")
    for k, name in enumerate(("obs", "reward", "terminated", "truncated")):
        assert data_equivalence(first[k], second[k]), \
            f"step(): {name} differs between two runs from seed {seed}"
    assert first[4].keys() == second[4].keys(), "step(): info keys differ between two runs"
    assert _rng_state(env) == state, "step(): np_random differs between two runs"


def check_step_result(env: Any, result: Any, method: str) -> None:
    assert isinstance(result, tuple) and len(result) == 5, \
        f"{method} returned {type(result).__name__} of {len(result)}, not a 5-tuple"
    obs, reward, terminated, truncated, info = result
    check_obs(obs, env.observation_space, method)
    assert isinstance(reward, (float, int, np.floating, np.integer)) and \
        not isinstance(reward, (bool, np.bool_)), f"{method}: reward is {type(reward).__name__}"
    assert np.isfinite(reward), f"{method}: reward {reward}"
    for name, flag in (("terminated", terminated), ("truncated", truncated)):
        assert isinstance(flag, (bool, np.bool_)), f"{method}: {name} is {type(flag).__name__}"
    assert isinstance(info, dict), f"{method}: info is {type(info).__name__}"


def check_action_sample_determinism(env: Any) -> None:
    env.action_space.seed(42)
    a = [env.action_space.sample() for _ in range(3)]
    env.action_space.seed(42)
    b = [env.action_space.sample() for _ in range(3)]
    assert all(data_equivalence(x, y) for x, y in zip(a, b)), \
        "action_space.sample() differs after the same seed"
    assert all(env.action_space.contains(x) for x in a)


def check_episode(env: Any, max_steps: int) -> None:
    """An episode of sampled actions ends, every step well formed."""
    env.reset(seed=7)
    env.action_space.seed(7)
    for k in range(max_steps):
        result = env.step(env.action_space.sample())
        check_step_result(env, result, f"step {k}")
        if result[2] or result[3]:
            return
    raise AssertionError(f"no episode end in {max_steps} steps")


def check_render(env: Any) -> None:
    modes = env.metadata.get("render_modes")
    assert isinstance(modes, (list, tuple)), "metadata['render_modes'] is not a list"
    assert env.render_mode is None or env.render_mode in modes, \
        f"render_mode {env.render_mode!r} not in metadata['render_modes'] {modes}"
    fps = env.metadata.get("render_fps")
    assert fps is None or (isinstance(fps, (int, float)) and fps > 0), f"render_fps {fps!r}"
    if env.render_mode == "rgb_array":
        env.reset(seed=0)
        for _ in range(2):
            frame = env.render()
            assert isinstance(frame, np.ndarray) and frame.dtype == np.uint8, \
                f"render(): {type(frame).__name__}"
            assert frame.ndim == 3 and frame.shape[2] == 3, f"render(): shape {frame.shape}"
            _, _, terminated, truncated, _ = env.step(env.action_space.sample())
            if terminated or truncated:
                env.reset()


def check_close(env: Any) -> None:
    env.close()
    env.close()


def check_env(env: Any, max_steps: int = 200) -> None:
    """Every check above, in gymnasium's order."""
    for name in ("reset", "step", "render", "close", "action_space", "observation_space",
                 "metadata", "np_random"):
        assert hasattr(env, name), f"the environment has no {name}"
    check_space(env.action_space, "action_space", action=True)
    check_space(env.observation_space, "observation_space")
    check_reset_signature(env)
    check_reset_return_type(env)
    check_reset_seed_determinism(env)
    check_step_determinism(env)
    check_action_sample_determinism(env)
    check_episode(env, max_steps)
    check_render(env)
    check_close(env)
