"""Environment.render / render_frames (python/environment_binding.cc,
render/picture.h): gymnasium's rgb_array convention, and the very pixels of
`tooluse render`."""

from __future__ import annotations

from pathlib import Path

import matplotlib.image
import numpy as np
import pytest

import tooluse


def cli_png(cli, tmp_path, *args) -> np.ndarray:
    out = tmp_path / "cli.png"
    r = cli("render", *args, "--output", out)
    assert r.returncode == 0, r.stderr
    return (matplotlib.image.imread(out)[:, :, :3] * 255).round().astype(np.uint8)


def motor_arg(m) -> str:
    return ",".join(f"{v:.17g}" for v in m)


def test_rgb_array_convention(tool_movements):
    env = tooluse.Environment()
    image = env.render(tool_movements[0], size=(320, 200))
    assert image.shape == (200, 320, 3) and image.dtype == np.uint8
    assert image.flags.c_contiguous
    assert (image[-1, -1] == 255).all()  # the background is white
    rest = env.render(size=(64, 48), caption=False)
    assert rest.shape == (48, 64, 3)
    frames = env.render_frames(tool_movements[0], size=(64, 48))
    assert frames.shape == (50, 48, 64, 3) and frames.dtype == np.uint8


@pytest.mark.parametrize("python_args,cli_args", [
    (dict(snapshots=8), ["--snapshots", "8"]),
    (dict(step=12, size=(400, 300)), ["--step", "12", "--size", "400x300"]),
    (dict(step="rest", caption=False), ["--step", "rest", "--no-caption"]),
    (dict(view=(-1.0, 1.0, 0.0, 1.5), size=(200, 160)), ["--view=-1,1,0,1.5", "--size", "200x160"]),
])
def test_pixels_equal_the_cli(cli, tmp_path, tool_movements, python_args, cli_args):
    m = tool_movements[250]  # moves the sphere
    env = tooluse.Environment()
    image = env.render(m, **python_args)
    expected = cli_png(cli, tmp_path, "--motor", motor_arg(m), *cli_args)
    np.testing.assert_array_equal(image, expected)


def test_box2d_snapshot_equals_the_cli(cli, tmp_path, tool_movements):
    m = tool_movements[300]
    env = tooluse.Environment("paper", "box2d", "physical")
    image = env.render(m, snapshots=4, size=(300, 300))
    expected = cli_png(cli, tmp_path, "--engine", "box2d", "--contact", "physical", "--motor",
                       motor_arg(m), "--snapshots", "4", "--size", "300x300")
    np.testing.assert_array_equal(image, expected)


def test_frames_are_the_steps(tool_movements):
    env = tooluse.Environment()
    m = tool_movements[5]
    frames = env.render_frames(m, size=(96, 80))
    for t in (0, 24, 49):
        np.testing.assert_array_equal(frames[t], env.render(m, step=t, size=(96, 80)))
    np.testing.assert_array_equal(frames[-1], env.render(m, size=(96, 80)))


def test_an_edited_style_file_is_read_again(tmp_path):
    import os
    import shutil
    style = tmp_path / "style.toml"
    shutil.copy(Path(tooluse.assets_dir()) / "render" / "style.toml", style)
    env = tooluse.Environment()
    white = env.render(size=(32, 32), caption=False, style=str(style))
    assert tuple(white[0, 0]) == (255, 255, 255)
    style.write_text(style.read_text().replace('background = "#ffffff"', 'background = "#000000"'))
    stat = style.stat()
    os.utime(style, ns=(stat.st_atime_ns, stat.st_mtime_ns + 10**9))  # a later mtime, surely
    black = env.render(size=(32, 32), caption=False, style=str(style))
    assert tuple(black[0, 0]) == (0, 0, 0)
