"""examples/train_lap.py learns: a few generations of the cross-entropy method raise the return."""

import importlib.util

from conftest import SOURCE


def load_example():
    spec = importlib.util.spec_from_file_location("train_lap", SOURCE / "examples" / "train_lap.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_a_few_generations_raise_the_return():
    import torch  # noqa: F401  python3-torch: tools/install_deps.sh installs it

    example = load_example()
    curve = example.train(generations=6, population=16, elite_fraction=0.2, time_limit_s=6.0,
                          seed=1, threads=0, log=lambda line: None)
    assert len(curve) == 6
    first, last = curve[0], curve[-1]
    # The population as a whole, and its elites, ride further along the line.
    assert last["population_return"] > first["population_return"] + 5.0, curve
    assert last["elite_return"] > first["elite_return"], curve
    # Deterministic: the same seed, the same curve.
    again = example.train(generations=2, population=16, elite_fraction=0.2, time_limit_s=6.0,
                          seed=1, threads=0, log=lambda line: None)
    assert [c["elite_return"] for c in again] == [c["elite_return"] for c in curve[:2]]
