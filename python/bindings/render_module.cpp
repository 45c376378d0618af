// _singletrack_render: frames of a task's simulation as numpy arrays, drawn by the player's
// renderer off screen (render/scene/offscreen_view.hpp) -- what the environments' render()
// gives in render_mode "rgb_array". A module of its own, so that importing singletrack needs no
// OpenGL; this one needs a display (X11, or Xvfb) when a Viewer is made.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstring>
#include <stdexcept>

#include "scene/offscreen_view.hpp"
#include "singletrack/error.hpp"

namespace py = pybind11;
using singletrack::Simulation;
using singletrack::render::OffscreenView;

namespace {

const Simulation& simulation_of(const py::capsule& capsule) {
  if (std::strcmp(capsule.name(), "singletrack.Simulation") != 0)
    throw std::invalid_argument("expected a task's simulation (Task._simulation_capsule())");
  return *static_cast<const Simulation*>(capsule.get_pointer());
}

py::array_t<std::uint8_t> draw(OffscreenView& view, const py::capsule& capsule, double dt) {
  if (!(dt >= 0)) throw std::invalid_argument("dt must be a number >= 0");
  const std::vector<std::uint8_t> rgb = view.draw(simulation_of(capsule), dt);
  py::array_t<std::uint8_t> out(
      {py::ssize_t(view.height()), py::ssize_t(view.width()), py::ssize_t(3)});
  std::memcpy(out.mutable_data(), rgb.data(), rgb.size());
  return out;
}

}  // namespace

PYBIND11_MODULE(_singletrack_render, m) {
  m.doc() = "Frames of a Singletrack task drawn off screen (render_mode 'rgb_array')";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const singletrack::InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  py::class_<OffscreenView>(m, "Viewer")
      .def(py::init<int, int>(), py::arg("width"), py::arg("height"))
      .def("draw", &draw, py::arg("simulation"), py::arg("dt"),
           "The simulation now through the chase camera: an array (height, width, 3) of uint8")
      .def_property_readonly("width", &OffscreenView::width)
      .def_property_readonly("height", &OffscreenView::height);
}
