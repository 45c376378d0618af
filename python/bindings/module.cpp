// The Python module's native part, singletrack._singletrack (docs/PYTHON.md): run() a scenario,
// the tasks (TaskEnv) and their vectorised form (VectorTaskEnv), bound with pybind11 and numpy.
// The Python package around it (python/singletrack/) adds the Gymnasium-style classes.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "singletrack/batch.hpp"
#include "singletrack/controller_env.hpp"
#include "singletrack/error.hpp"
#include "singletrack/expectations.hpp"
#include "singletrack/replay.hpp"
#include "singletrack/simulation.hpp"
#include "singletrack/task_env.hpp"
#include "singletrack/telemetry.hpp"
#include "singletrack/vector_task_env.hpp"
#include "singletrack/version.hpp"
#include "toml_from_python.hpp"

namespace py = pybind11;
using namespace singletrack;

namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

// `set`: a dict of dotted scenario keys to values, or a list of "KEY=VALUE" strings (as
// singletrack-run's --set takes them).
std::vector<std::string> assignments(const py::object& set) {
  std::vector<std::string> out;
  if (set.is_none()) return out;
  if (py::isinstance<py::dict>(set)) {
    for (const auto& [k, v] : set.cast<py::dict>()) {
      const std::string key = py::str(k).cast<std::string>();
      out.push_back(key + "=" + python::toml_value_text(v, "set", key));
    }
    return out;
  }
  if (py::isinstance<py::str>(set))
    throw InputError("set", set.cast<std::string>(),
                     "expected a dict of KEY: VALUE or a list of \"KEY=VALUE\" strings");
  for (const py::handle item : set) out.push_back(py::str(item).cast<std::string>());
  return out;
}

Scenario scenario_from(const py::object& scenario, const py::object& set) {
  const auto sets = assignments(set);
  if (py::isinstance<py::dict>(scenario)) {
    const toml::table table = python::toml_table(scenario.cast<py::dict>(), "scenario");
    return parse_scenario_text(python::toml_text(table), "scenario (dict)",
                               std::filesystem::current_path(), sets);
  }
  if (py::isinstance<py::str>(scenario) || py::hasattr(scenario, "__fspath__"))
    return load_scenario(std::filesystem::path(py::str(scenario).cast<std::string>()), sets);
  throw InputError("scenario", "scenario", "expected a scenario file's path or a dict of its keys");
}

std::string options_text(const py::dict& options) {
  return python::toml_text(python::toml_table(options, "options"));
}

py::tuple run(const py::object& scenario_arg, const py::object& set) {
  const Scenario scenario = scenario_from(scenario_arg, set);
  MemoryTelemetry telemetry;
  RunSummary summary;
  {
    py::gil_scoped_release free;
    summary = run_scenario(scenario, &telemetry);
  }
  py::dict columns;
  const auto& names = telemetry.columns();
  const auto& rows = telemetry.rows();
  const std::size_t numbers = rows.empty() ? 0 : rows.front().values.size();
  for (std::size_t c = 0; c < names.size(); ++c) {
    if (c < numbers) {
      Array column(py::ssize_t(rows.size()));
      auto out = column.mutable_unchecked<1>();
      for (std::size_t r = 0; r < rows.size(); ++r) out(py::ssize_t(r)) = rows[r].values[c];
      columns[py::str(names[c])] = column;
    } else {
      py::list texts;
      for (const auto& row : rows) {
        const std::size_t t = c - numbers;
        texts.append(t < row.texts.size() ? row.texts[t] : row.events);
      }
      columns[py::str(names[c])] = py::module_::import("numpy").attr("array")(texts, "object");
    }
  }
  const py::object json = py::module_::import("json");
  return py::make_tuple(columns, json.attr("loads")(summary_json(summary)));
}

// Runs of one scenario, each with its own --set assignments, `threads` at a time (a sweep's
// local runs, or one run on a Dask worker): for each, (exit_code, error, [(figure, value)],
// telemetry CSV text or None). exit_code 0 ran, 2 bad input, 1 another failure, as in a batch.
py::list run_sweep_points(const py::object& scenario_arg,
                          const std::vector<std::vector<std::string>>& points, int threads,
                          bool telemetry) {
  // The scenario as text (a dict's TOML, or the file's path) so that every run parses it anew.
  std::optional<std::string> text;
  std::string path;
  if (py::isinstance<py::dict>(scenario_arg))
    text = python::toml_text(python::toml_table(scenario_arg.cast<py::dict>(), "scenario"));
  else if (py::isinstance<py::str>(scenario_arg) || py::hasattr(scenario_arg, "__fspath__"))
    path = py::str(scenario_arg).cast<std::string>();
  else
    throw InputError("scenario", "scenario",
                     "expected a scenario file's path or a dict of its keys");
  std::vector<BatchJob> jobs(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    BatchJob& job = jobs[i];
    job.assignments = points[i];
    job.keep_telemetry = telemetry;
    if (text) {
      job.scenario_text = text;
      job.scenario_name = "scenario (dict)";
      job.scenario = std::filesystem::current_path();
    } else {
      job.scenario = path;
    }
  }
  std::vector<BatchResult> results;
  {
    py::gil_scoped_release free;
    results = run_batch(jobs, threads);
  }
  py::list out;
  for (const BatchResult& r : results) {
    py::list figures;
    if (r.exit_code == 0)
      for (const auto& [name, value] : summary_figures(r.summary))
        figures.append(py::make_tuple(name, value));
    out.append(py::make_tuple(r.exit_code, r.error, figures,
                              telemetry && r.exit_code == 0 ? py::object(py::str(r.telemetry_csv))
                                                            : py::object(py::none())));
  }
  return out;
}

// The summary figures' names, in the results table's order.
std::vector<std::string> summary_figure_names() {
  std::vector<std::string> names;
  for (const auto& [name, value] : summary_figures(RunSummary{})) names.push_back(name);
  return names;
}

Array vector(const std::vector<double>& v) {
  Array out(py::ssize_t(v.size()));
  std::copy(v.begin(), v.end(), out.mutable_data());
  return out;
}

py::tuple box(const Box& b) {
  return py::make_tuple(b.names, vector(b.low), vector(b.high));
}

std::vector<double> action_vector(const Array& action) {
  if (action.ndim() != 1) throw std::invalid_argument("an action is a 1-d array");
  return {action.data(), action.data() + action.size()};
}

// A task's saved state, for env.save() / env.restore(s).
struct Snapshot {
  std::shared_ptr<const TaskSnapshot> state;
};

class Task {
 public:
  Task(const std::string& id, const py::dict& options)
      : env_(make_task(id, options_text(options))) {}

  Array reset(std::optional<std::uint64_t> seed) {
    std::vector<double> obs;
    {
      py::gil_scoped_release free;
      obs = env_->reset(seed);
    }
    return vector(obs);
  }

  py::tuple step(const Array& action_array) {
    const std::vector<double> action = action_vector(action_array);
    TaskStep s;
    {
      py::gil_scoped_release free;
      s = env_->step(action);
    }
    py::dict info;
    info["t_s"] = s.t_s;
    info["progress_m"] = s.progress_m;
    for (const auto& [name, value] : s.figures) info[py::str(name)] = value;
    info["events"] = s.events;
    return py::make_tuple(vector(s.observation), s.reward, s.terminated, s.truncated, info);
  }

  Snapshot save() const { return {env_->save()}; }
  Array restore(const Snapshot& s) {
    if (!s.state) throw std::invalid_argument("an empty snapshot");
    return vector(env_->restore(*s.state));
  }
  TaskEnv& env() { return *env_; }

 private:
  std::unique_ptr<TaskEnv> env_;
};

class Vector {
 public:
  Vector(const std::string& id, int count, const py::dict& options, int threads)
      : env_(id, count, options_text(options), threads) {}

  Array reset(std::optional<std::uint64_t> seed) {
    Array obs({py::ssize_t(env_.count()), py::ssize_t(env_.observation_space().size())});
    double* data = obs.mutable_data();
    {
      py::gil_scoped_release free;
      env_.reset(seed, data);
    }
    return obs;
  }

  py::tuple step(const Array& actions) {
    const auto n = py::ssize_t(env_.count());
    const auto width = py::ssize_t(env_.action_space().size());
    if (actions.ndim() != 2 || actions.shape(0) != n || actions.shape(1) != width)
      throw std::invalid_argument("actions must be an array of shape (" + std::to_string(n) + ", " +
                                  std::to_string(width) + ")");
    const auto obs_width = py::ssize_t(env_.observation_space().size());
    Array obs({n, obs_width}), final_obs({n, obs_width}), rewards(n);
    py::array_t<bool> terminated(n), truncated(n);
    std::fill(final_obs.mutable_data(), final_obs.mutable_data() + n * obs_width, NAN);
    VectorTaskEnv::StepOut out{obs.mutable_data(), rewards.mutable_data(),
                               reinterpret_cast<std::uint8_t*>(terminated.mutable_data()),
                               reinterpret_cast<std::uint8_t*>(truncated.mutable_data()),
                               final_obs.mutable_data()};
    {
      py::gil_scoped_release free;
      env_.step(actions.data(), out);
    }
    return py::make_tuple(obs, rewards, terminated, truncated, final_obs);
  }

  // Steps with the same actions `steps` times inside C++ (no Python between steps): what the
  // benchmark measures the Python loop against. Returns the wall time, s.
  double step_in_cpp(const Array& actions, long long steps) {
    const auto n = std::size_t(env_.count());
    const std::size_t obs_width = env_.observation_space().size();
    std::vector<double> obs(n * obs_width), final_obs(n * obs_width), rewards(n);
    std::vector<std::uint8_t> terminated(n), truncated(n);
    VectorTaskEnv::StepOut out{obs.data(), rewards.data(), terminated.data(), truncated.data(),
                               final_obs.data()};
    py::gil_scoped_release free;
    const auto start = std::chrono::steady_clock::now();
    for (long long i = 0; i < steps; ++i) env_.step(actions.data(), out);
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }

  VectorTaskEnv& env() { return env_; }

 private:
  VectorTaskEnv env_;
};

// The benchmark's baseline: one ControllerEnv stepped `steps` times in C++ with fixed controls
// (a throttle), riding the episodes the task would -- the scenario of its first episode (seed
// 0), started again where the task ends an episode (a fall, the time limit). Returns the wall
// time of the steps, s.
double controller_env_baseline(const std::string& id, const py::dict& options, double throttle,
                               long long steps) {
  auto task = make_task(id, options_text(options));
  task->reset(0);
  const Scenario scenario = task->simulation().scenario();
  py::gil_scoped_release free;
  ControllerEnv env(task->action_repeat());
  env.reset(scenario);
  Controls c;
  c.throttle = throttle;
  const auto start = std::chrono::steady_clock::now();
  for (long long i = 0; i < steps; ++i) {
    const Observation o = env.step(c);
    if (o.done || std::find(o.events.begin(), o.events.end(), "fall_start") != o.events.end())
      env.reset(scenario);
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

PYBIND11_MODULE(_singletrack, m) {
  m.doc() = "Singletrack's simulation: scenarios, tasks and vectorised tasks (docs/PYTHON.md)";
  m.attr("__version__") = kVersion;
  m.attr("physics_version") = kPhysicsVersion;

  // Bad input is a ValueError with the message the programs print after "error: ".
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const std::invalid_argument& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const std::logic_error& e) {
      PyErr_SetString(PyExc_RuntimeError, e.what());
    }
  });

  m.def("run", &run, py::arg("scenario"), py::arg("set") = py::none(),
        "Runs a scenario (a path or a dict of its keys) to its end: (telemetry, summary).");
  m.def("task_ids", &task_ids);
  m.def("run_sweep_points", &run_sweep_points, py::arg("scenario"), py::arg("points"),
        py::arg("threads"), py::arg("telemetry"));
  m.def("summary_figure_names", &summary_figure_names);
  m.def("toml_value_text", &python::toml_value_text, py::arg("value"), py::arg("what"),
        py::arg("key"));
  m.def("controller_env_baseline", &controller_env_baseline, py::arg("id"), py::arg("options"),
        py::arg("throttle"), py::arg("steps"));

  py::class_<Snapshot>(m, "Snapshot", "A task's whole state (env.save()).");

  py::class_<Task>(m, "Task")
      .def(py::init<const std::string&, const py::dict&>(), py::arg("id"),
           py::arg("options") = py::dict())
      .def("reset", &Task::reset, py::arg("seed") = py::none())
      .def("step", &Task::step, py::arg("action"))
      .def("save", &Task::save)
      .def("restore", &Task::restore, py::arg("snapshot"))
      .def_property_readonly("id", [](Task& t) { return t.env().id(); })
      .def_property_readonly("observation_box",
                             [](Task& t) { return box(t.env().observation_space()); })
      .def_property_readonly("action_box", [](Task& t) { return box(t.env().action_space()); })
      .def_property_readonly("action_repeat", [](Task& t) { return t.env().action_repeat(); })
      .def_property_readonly("time_limit_s", [](Task& t) { return t.env().time_limit_s(); })
      .def_property_readonly("step_hz",
                             [](Task& t) { return t.env().simulation().scenario().step_hz; })
      .def_property_readonly("state_hash",
                             [](Task& t) { return t.env().simulation().state_hash(); })
      .def_property_readonly("time_s", [](Task& t) { return t.env().simulation().time_s(); })
      // The episode's simulation for _singletrack_render (valid while this task lives).
      .def("_simulation_capsule", [](Task& t) {
        return py::capsule(static_cast<const void*>(&t.env().simulation()),
                           "singletrack.Simulation");
      });

  py::class_<Vector>(m, "Vector")
      .def(py::init<const std::string&, int, const py::dict&, int>(), py::arg("id"),
           py::arg("count"), py::arg("options") = py::dict(), py::arg("threads") = 0)
      .def("reset", &Vector::reset, py::arg("seed") = py::none())
      .def("step", &Vector::step, py::arg("actions"))
      .def("step_in_cpp", &Vector::step_in_cpp, py::arg("actions"), py::arg("steps"))
      .def_property_readonly("count", [](Vector& v) { return v.env().count(); })
      .def_property_readonly("threads", [](Vector& v) { return v.env().threads(); })
      .def_property_readonly("observation_box",
                             [](Vector& v) { return box(v.env().observation_space()); })
      .def_property_readonly("action_box", [](Vector& v) { return box(v.env().action_space()); });
}
