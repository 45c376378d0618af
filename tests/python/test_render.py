"""render() in render_mode "rgb_array": the player's chase view of the task's simulation as a
numpy array, drawn off screen. Needs a display: a virtual one (Xvfb) is started when there is
none, as the render tests do."""

import os
import shutil
import subprocess

import numpy as np
import pytest

import singletrack

LAP = "Singletrack/Lap-v0"


@pytest.fixture(scope="module", autouse=True)
def display():
    if os.environ.get("DISPLAY"):
        yield
        return
    if shutil.which("Xvfb") is None:
        pytest.fail("no display and no Xvfb (tools/install_deps.sh installs xvfb)")
    read, write = os.pipe()
    xvfb = subprocess.Popen(["Xvfb", "-displayfd", str(write), "-screen", "0", "1024x768x24",
                             "-nolisten", "tcp"], pass_fds=(write,), stderr=subprocess.DEVNULL)
    os.close(write)
    # Xvfb writes the number and then the newline, and dies if the pipe is closed between the
    # two: read up to the newline.
    text = b""
    while not text.endswith(b"\n"):
        chunk = os.read(read, 16)
        if not chunk:
            pytest.fail("Xvfb did not start (no display number on -displayfd)")
        text += chunk
    os.close(read)
    number = text.decode().strip()
    os.environ["DISPLAY"] = ":" + number
    yield
    del os.environ["DISPLAY"]
    xvfb.terminate()
    xvfb.wait()


def rider_pixels(frame):
    """The rider's red jersey and body, in the middle third of the frame."""
    h, w, _ = frame.shape
    middle = frame[h // 3: h, w // 3: 2 * w // 3].astype(int)
    r, g, b = middle[..., 0], middle[..., 1], middle[..., 2]
    return int(np.count_nonzero((r > 140) & (g < 90) & (b < 90)))


def test_an_rgb_array_of_the_chase_view():
    env = singletrack.make(LAP, render_mode="rgb_array", width=320, height=180)
    with pytest.raises(RuntimeError, match="reset"):
        env.render()
    env.reset(seed=2)
    frame = env.render()
    assert frame.shape == (180, 320, 3) and frame.dtype == np.uint8
    sky, ground = frame[:20].astype(int), frame[-40:].astype(int)
    assert (sky[..., 2] > sky[..., 0] + 10).mean() > 0.9  # a blue sky over the track
    assert np.abs(ground.mean(axis=(0, 1)) - sky.mean(axis=(0, 1))).max() > 30
    assert rider_pixels(frame) > 100  # the bike's rider, in the middle of the view
    # The same state drawn again is the same picture; riding on changes it.
    assert np.array_equal(env.render(), frame)
    action = np.zeros(env.action_space.shape)
    action[list(env.action_names).index("throttle")] = 0.5
    for _ in range(60):
        env.step(action)
    later = env.render()
    assert np.abs(later.astype(int) - frame).mean() > 1.0
    assert rider_pixels(later) > 100  # the chase camera keeps him in view
    env.close()


def test_the_balance_task_renders_too_and_modes_are_checked():
    env = singletrack.make("Singletrack/Balance-v0", render_mode="rgb_array", width=160, height=90)
    env.reset(seed=0)
    assert env.render().shape == (90, 160, 3)
    assert singletrack.make(LAP).render() is None  # no render mode: None (Gymnasium's rule)
    with pytest.raises(ValueError, match="human"):
        singletrack.make(LAP, render_mode="human")
    tiny = singletrack.make(LAP, render_mode="rgb_array", width=4, height=4)
    tiny.reset(seed=0)
    with pytest.raises(ValueError, match="4 x 4"):
        tiny.render()
