// `import mapfkc`: the validator, the importers, the planner, the generator
// and the executor in-process (docs/python.md). mapfkc::InputError becomes
// mapfkc.InputError (a ValueError) with the CLI's one-line message.
#include <cmath>
#include <optional>

#include "bindings.hpp"
#include "mapfkc/base/input_error.hpp"
#include "mapfkc/base/message_text.hpp"

#ifndef MAPFKC_VERSION
#define MAPFKC_VERSION "unknown"
#endif

namespace mapfkc::python {

namespace {

/// The JSON pointer of the first float in `value` that is not finite, "" if
/// there is none at all (json.dumps refused it for another reason).
std::optional<std::string> non_finite_at(const py::handle& value, const std::string& pointer,
                                         std::string& what) {
  if (py::isinstance<py::float_>(value)) {
    const double v = value.cast<double>();
    if (std::isfinite(v)) return std::nullopt;
    what = std::isnan(v) ? "NaN" : v > 0 ? "infinity" : "-infinity";
    return pointer;
  }
  if (py::isinstance<py::dict>(value)) {
    for (const auto& [key, item] : value.cast<py::dict>()) {
      const std::string name = py::str(key).cast<std::string>();
      if (auto at = non_finite_at(item, pointer + "/" + name, what)) return at;
    }
  } else if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    std::size_t i = 0;
    for (const py::handle item : value) {
      if (auto at = non_finite_at(item, pointer + "/" + std::to_string(i++), what)) return at;
    }
  }
  return std::nullopt;
}

}  // namespace

std::string json_text(const py::handle& value, const std::string& name) {
  // json.dumps would write NaN, which the readers then refuse quoting a JSON
  // column the caller never saw: say which value it is instead.
  std::string what;
  if (const std::optional<std::string> at = non_finite_at(value, "", what))
    throw InputError(name, *at, what + " is not a number the format allows (numbers are finite)");
  return py::module_::import("json").attr("dumps")(value).cast<std::string>();
}

py::object from_json_text(const std::string& text) {
  return py::module_::import("json").attr("loads")(text);
}

namespace {

std::optional<double> checked(const char* name, std::optional<double> value, bool zero_allowed) {
  if (!value) return value;
  const double v = *value;
  if (std::isfinite(v) && (v > 0.0 || (zero_allowed && v == 0.0))) return value;
  throw InputError(name, "",
                   std::string("must be ") +
                       (zero_allowed ? "zero or a positive number" : "a positive number") +
                       ", found '" + message_number(v) + "'");
}

}  // namespace

std::optional<double> positive(const char* name, std::optional<double> value) {
  return checked(name, value, false);
}
std::optional<double> non_negative(const char* name, std::optional<double> value) {
  return checked(name, value, true);
}

ModelOverrides model_overrides(std::optional<double> radius, std::optional<double> v_max,
                               std::optional<double> a_max, std::optional<double> d_max,
                               std::optional<double> turn_time) {
  ModelOverrides model;
  model.radius = positive("radius", radius);
  model.v_max = positive("v_max", v_max);
  model.a_max = positive("a_max", a_max);
  model.d_max = positive("d_max", d_max);
  model.turn_time = non_negative("turn_time", turn_time);
  return model;
}

}  // namespace mapfkc::python

PYBIND11_MODULE(_mapfkc, m) {
  namespace py = pybind11;
  m.doc() =
      "mapfkc: multi-agent path finding with kinematic constraints.\n"
      "Plans that respect speed and acceleration limits, an independent\n"
      "continuous-time validator, and importers of other planners' plans.";
  m.attr("__version__") = MAPFKC_VERSION;

  // Bad input: the message `mapfkc` prints after "mapfkc: error: ", with
  // its parts as attributes.
  static py::exception<mapfkc::InputError> input_error(m, "InputError", PyExc_ValueError);
  input_error.doc() =
      "Bad input: a malformed file, an unknown name, a value out of range. str() is the\n"
      "one line `mapfkc` prints (file, place, message); .file, .where and .message hold\n"
      "its parts. A plan that is well-formed but infeasible is no error: it is a Report.";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const mapfkc::InputError& e) {
      py::object error = py::handle(input_error.ptr())(e.what());
      error.attr("file") = e.file();
      error.attr("where") = e.where();
      error.attr("message") = e.message();
      PyErr_SetObject(input_error.ptr(), error.ptr());
    }
  });

  mapfkc::python::bind_plan(m);
  mapfkc::python::bind_report(m);
  mapfkc::python::bind_import(m);
  mapfkc::python::bind_planner(m);
  mapfkc::python::bind_execute(m);
}
