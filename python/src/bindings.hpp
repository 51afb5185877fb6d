// The pieces of the Python module `mapfkc._mapfkc`, one area per source file
// (plans, reports, importers, the planner and the generator, the executor),
// and the
// conversions they share. Each binding forwards to one library call.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/operators.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "mapfkc/format/model.hpp"

namespace mapfkc::python {

namespace py = pybind11;

void bind_plan(py::module_& m);
void bind_report(py::module_& m);
void bind_import(py::module_& m);
void bind_planner(py::module_& m);
void bind_execute(py::module_& m);

/// A dict (or list) as JSON text, through Python's json module, for the
/// library's readers: a dict is read exactly as the same file would be.
/// InputError naming `name` and the JSON pointer of a float that is not
/// finite (NaN, infinity), which no mapfkc format allows.
std::string json_text(const py::handle& value, const std::string& name = "<dict>");
/// JSON text as Python objects (json.loads).
py::object from_json_text(const std::string& text);

/// The ids of a plan's or an instance's agents, in their order, as an int64 array.
template <typename Agent>
py::array_t<std::int64_t> ids_array(const std::vector<Agent>& agents) {
  py::array_t<std::int64_t> out(static_cast<py::ssize_t>(agents.size()));
  std::int64_t* id = out.mutable_data();
  for (const Agent& agent : agents) *id++ = agent.id;
  return out;
}

/// The checks the CLI makes on its model flags, with its messages (the
/// keyword's name in place of the flag): InputError unless positive (or,
/// for non_negative, zero or positive) and finite.
std::optional<double> positive(const char* name, std::optional<double> value);
std::optional<double> non_negative(const char* name, std::optional<double> value);

/// The model keywords radius, v_max, a_max, d_max, turn_time, each
/// optional, checked as the CLI checks its model flags.
ModelOverrides model_overrides(std::optional<double> radius, std::optional<double> v_max,
                               std::optional<double> a_max, std::optional<double> d_max,
                               std::optional<double> turn_time);

}  // namespace mapfkc::python
