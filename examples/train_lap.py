"""Learns to ride Singletrack/Lap-v0 with the cross-entropy method and a small PyTorch policy.

A population of policies rides the task together in one singletrack.VectorEnv (one world per
candidate, stepped on C++ threads); each generation keeps the best fifth and draws the next
population around them. The policy maps the observation to the lean target and the throttle
(the brakes and the rider's fore-aft lean stay at 0): it has to learn to steer along the
centerline -- a lean turns the bike (seed 001 sec. 2.3) -- and to keep its speed. Return = metres
along the centerline in the episode, less the task's penalties for a fall or leaving the line.

    PYTHONPATH=build/python /usr/bin/python3 examples/train_lap.py --generations 30 \
        --curve curve.csv --plot docs/python_learning_curve.png

docs/PYTHON.md shows the curve of a full run and its time on the 2-core development machine.
"""

import argparse
import csv
import math
import subprocess
import sys
import time

import numpy as np
import torch

import singletrack


class Policy(torch.nn.Module):
    """observation -> (throttle 0..1, lean target +-max_lean_deg); one hidden layer."""

    def __init__(self, observations, hidden, max_lean_deg):
        super().__init__()
        self.hidden = torch.nn.Linear(observations, hidden)
        self.out = torch.nn.Linear(hidden, 2)
        self.max_lean_deg = max_lean_deg

    def forward(self, obs):
        z = self.out(torch.tanh(self.hidden(obs)))
        return torch.sigmoid(z[..., 0]), self.max_lean_deg * torch.tanh(z[..., 1])


def batched_actions(params, template, obs, scale):
    """Each row's action from its own candidate's parameters (a batched forward pass)."""
    n = obs.shape[0]
    x = torch.as_tensor(obs / scale, dtype=torch.float64)
    hidden, out = template.hidden, template.out
    sizes = [hidden.weight.numel(), hidden.bias.numel(), out.weight.numel(), out.bias.numel()]
    w1, b1, w2, b2 = torch.split(params, sizes, dim=1)
    w1 = w1.reshape(n, *hidden.weight.shape)
    w2 = w2.reshape(n, *out.weight.shape)
    h = torch.tanh(torch.bmm(w1, x.unsqueeze(2)).squeeze(2) + b1)
    z = torch.bmm(w2, h.unsqueeze(2)).squeeze(2) + b2
    throttle = torch.sigmoid(z[:, 0])
    lean = template.max_lean_deg * torch.tanh(z[:, 1])
    actions = np.zeros((n, 5))
    actions[:, 0] = throttle.numpy()
    actions[:, 3] = lean.numpy()
    return actions


def evaluate(vec, params, template, scale, seed, steps):
    """Each candidate's return over its first episode (all start in the same generation's seed
    range; rows that end are not counted after their end)."""
    obs, _ = vec.reset(seed=seed)
    returns = np.zeros(vec.num_envs)
    running = np.ones(vec.num_envs, dtype=bool)
    for _ in range(steps):
        obs, rewards, terminated, truncated, _ = vec.step(
            batched_actions(params, template, obs, scale))
        returns += np.where(running, rewards, 0.0)
        running &= ~(terminated | truncated)
        if not running.any():
            break
    return returns


def train(generations, population, elite_fraction, time_limit_s, seed, threads, log=print):
    torch.manual_seed(seed)
    torch.set_default_dtype(torch.float64)
    vec = singletrack.VectorEnv(population, threads=threads, time_limit_s=time_limit_s)
    names = list(vec.single_observation_space.names)
    # Observation scales: the quantities' usual sizes (metres ahead, m/s, radians).
    scale = np.array([40.0 if n.startswith("ahead_") else 10.0 if n.endswith("_m") or
                      n == "speed_mps" else 1.0 for n in names])
    template = Policy(len(names), 8, 25.0)
    dim = sum(p.numel() for p in template.parameters())
    mean = torch.nn.utils.parameters_to_vector(template.parameters()).detach().clone()
    std = torch.full((dim,), 0.5)
    steps = int(round(time_limit_s * 240 / 4)) + 1
    elites = max(2, int(round(elite_fraction * population)))
    curve = []
    start = time.perf_counter()
    for g in range(generations):
        params = mean + std * torch.randn(population, dim)
        params[0] = mean  # the current mean rides too: its return is the curve
        returns = evaluate(vec, params, template, scale, seed * 1000 + g * population, steps)
        best = torch.as_tensor(np.argsort(-returns)[:elites])
        mean = params[best].mean(dim=0)
        std = params[best].std(dim=0) + 0.02  # a floor keeps it exploring
        curve.append({"generation": g, "mean_policy_return": float(returns[0]),
                      "elite_return": float(returns[best.numpy()].mean()),
                      "population_return": float(returns.mean()),
                      "wall_s": time.perf_counter() - start})
        log(f"generation {g:3d}: mean policy {returns[0]:7.1f}  elite {curve[-1]['elite_return']:7.1f}"
            f"  population {returns.mean():7.1f}  ({curve[-1]['wall_s']:.1f} s)")
    return curve


def plot(curve_csv, png):
    """The learning curve with gnuplot (tools/install_deps.sh installs gnuplot-nox)."""
    script = (f"set terminal png size 900,540 noenhanced; set output '{png}';"
              "set datafile separator ',';"
              "set key autotitle columnhead bottom right; set xlabel 'generation';"
              "set ylabel 'return (m along the centerline)'; set grid;"
              "set title 'Lap-v0, cross-entropy method, 8-unit policy';"
              f"plot '{curve_csv}' using 1:2 with linespoints, '' using 1:3 with lines,"
              " '' using 1:4 with lines")
    subprocess.run(["gnuplot", "-e", script], check=True)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--generations", type=int, default=30)
    parser.add_argument("--population", type=int, default=32)
    parser.add_argument("--elite-fraction", type=float, default=0.2)
    parser.add_argument("--time-limit", type=float, default=15.0, help="episode length, s")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--threads", type=int, default=0, help="0: one per core")
    parser.add_argument("--curve", help="write the learning curve here (CSV)")
    parser.add_argument("--plot", help="and draw it to this PNG (needs --curve)")
    args = parser.parse_args()
    if args.generations < 1 or args.population < 4 or not 0 < args.elite_fraction < 1:
        parser.error("need generations >= 1, population >= 4, 0 < elite fraction < 1")
    if args.plot and not args.curve:
        parser.error("--plot needs --curve")
    curve = train(args.generations, args.population, args.elite_fraction, args.time_limit,
                  args.seed, args.threads)
    if args.curve:
        with open(args.curve, "w", newline="") as f:
            writer = csv.DictWriter(f, fieldnames=list(curve[0]))
            writer.writeheader()
            writer.writerows(curve)
        if args.plot:
            plot(args.curve, args.plot)
    first, last = curve[0]["mean_policy_return"], curve[-1]["mean_policy_return"]
    print(f"return {first:.1f} -> {last:.1f} in {curve[-1]['wall_s']:.0f} s")
    return 0 if math.isfinite(last) else 1


if __name__ == "__main__":
    sys.exit(main())
