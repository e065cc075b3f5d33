// The compiled part of the Python package `seastrip` (python/seastrip/__init__.py wraps it):
// each analysis takes a case as TOML text (the Python layer writes it from a dict), runs the
// scenario API and returns the result's labelled layout (io/dataset.hpp) as plain Python
// objects (numpy arrays, lists, dicts), from which the package builds an xarray.Dataset. Input
// errors become seastrip.InputError with every issue, numerical failures seastrip.NumericalError.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <complex>

#include "seastrip/core/version.hpp"
#include "seastrip/io/dataset.hpp"
#include "seastrip/io/hydro2d_output.hpp"
#include "seastrip/io/motions2d_output.hpp"
#include "seastrip/io/section_case.hpp"
#include "seastrip/io/ship_case.hpp"
#include "seastrip/io/ship_simulation_output.hpp"
#include "seastrip/io/simulate2d_output.hpp"
#include "seastrip/io/strip_output.hpp"

namespace py = pybind11;
using namespace seastrip;

namespace {

py::object attribute(const io::AttributeValue& value) {
  if (const auto* text = std::get_if<std::string>(&value)) return py::str(*text);
  if (const auto* number = std::get_if<double>(&value)) return py::float_(*number);
  return py::cast(std::get<std::vector<double>>(value));
}

py::dict attributes(const io::Attributes& list) {
  py::dict out;
  for (const auto& [name, value] : list) out[py::str(name)] = attribute(value);
  return out;
}

// {"coords": {name: (values, attrs)}, "variables": {name: (dims, values, attrs)}, "scalar_coords":
// [names], "attrs": {...}}; complex values as complex128 arrays (Capytaine's convention).
py::dict to_python(const io::Dataset& d) {
  d.check();
  std::map<std::string, std::size_t> sizes;
  py::dict coords, variables;
  for (const auto& c : d.coordinates) {
    sizes[c.name] = c.size();
    py::object values = c.labels.empty() ? py::object(py::array_t<double>(c.values.size(), c.values.data())) : py::cast(c.labels);
    coords[py::str(c.name)] = py::make_tuple(values, attributes(c.attributes));
  }
  py::list scalar_coords;
  for (const auto& v : d.variables) {
    std::vector<py::ssize_t> shape;
    for (const auto& dim : v.dimensions) shape.push_back(static_cast<py::ssize_t>(sizes.at(dim)));
    py::object values;
    if (v.is_complex()) {
      py::array_t<std::complex<double>> a(shape);
      auto* data = a.mutable_data();
      for (std::size_t i = 0; i < v.real.size(); ++i) data[i] = {v.real[i], v.imaginary[i]};
      values = a;
    } else {
      py::array_t<double> a(shape);
      std::copy(v.real.begin(), v.real.end(), a.mutable_data());
      values = a;
    }
    variables[py::str(v.name)] = py::make_tuple(py::cast(v.dimensions), values, attributes(v.attributes));
    if (v.scalar_coordinate) scalar_coords.append(v.name);
  }
  py::dict out;
  out["coords"] = coords;
  out["variables"] = variables;
  out["scalar_coords"] = scalar_coords;
  out["attrs"] = attributes(d.attributes);
  return out;
}

// Python sees the issues of an InputError (seastrip.InputError.issues); a case built from a dict
// has no lines worth showing (they would be lines of the generated TOML text).
struct Case {
  std::string text;
  std::string source;
  std::filesystem::path base;
  bool keep_lines = true;
};

template <class Read>
auto read_case(const Case& c, Read&& read) {
  try {
    return read(c.text, c.source, c.base);
  } catch (InputError& error) {
    if (c.keep_lines) throw;
    std::vector<InputIssue> issues = error.issues();
    for (auto& i : issues) {  // also the case's own parts, e.g. "case [section.points]"
      if (i.source.rfind(c.source, 0) == 0) i.line = 0;
    }
    throw InputError(issues);
  }
}

Case make_case(std::string text, std::string source, std::filesystem::path base, bool from_file) {
  return {std::move(text), std::move(source), std::move(base), from_file};
}

// A result's layout and warnings, computed without the GIL, then handed to Python with it.
struct Computed {
  io::Dataset dataset;
  std::vector<std::string> warnings;
};

template <class Analysis>
py::dict run_released(Analysis&& analysis) {
  Computed computed;
  {
    py::gil_scoped_release release;
    computed = analysis();
  }
  auto out = to_python(computed.dataset);
  out["warnings"] = computed.warnings;
  return out;
}

using Paths = std::vector<std::filesystem::path>;

py::dict run_hydro2d(const Case& c, const Paths& outputs) {
  return run_released([&] {
    const auto input = read_case(c, io::parse_hydro2d_case);
    const auto result = scenario::hydrodynamics(input.scenario);
    Computed out{io::hydrodynamics_dataset(result), result.warnings};
    for (const auto& path : outputs) {
      if (path.extension() == ".nc") {
        io::write_netcdf(path, out.dataset);
        continue;
      }
      io::write_hydro2d_csv(path, result);
      io::write_hydro2d_infinite_csv(io::infinite_frequency_csv_path(path), result);
      if (!result.elevation_points_y.empty()) io::write_hydro2d_elevation_csv(io::elevation_csv_path(path), result);
    }
    return out;
  });
}

py::dict run_motions2d(const Case& c, const Paths& outputs) {
  return run_released([&] {
    const auto result = scenario::motions(read_case(c, io::parse_motions2d_case).scenario);
    Computed out{io::section_motions_dataset(result), result.warnings};
    for (const auto& path : outputs) {
      if (path.extension() == ".nc") {
        io::write_netcdf(path, out.dataset);
      } else {
        io::write_motions2d_csv(path, result);
      }
    }
    return out;
  });
}

py::dict run_simulate2d(const Case& c, const Paths& outputs) {
  return run_released([&] {
    const auto result = scenario::simulate(read_case(c, io::parse_simulate2d_case).scenario);
    Computed out{io::section_simulation_dataset(result), result.warnings};
    for (const auto& path : outputs) {
      if (path.extension() == ".nc") {
        io::write_netcdf(path, out.dataset);
      } else {
        io::write_timeseries_csv(path, result.series);
        io::write_summary_csv(io::summary_csv_path(path), result.summary);
      }
    }
    return out;
  });
}

io::ShipCase ship_case(const Case& c) {
  return read_case(c, [](const std::string& text, const std::string& source, const std::filesystem::path& base) {
    return io::parse_ship_case(text, source, base);
  });
}

py::dict run_hydrostatics(const Case& c, const std::vector<double>& heels_deg, const Paths& outputs) {
  return run_released([&] {
    const auto result = scenario::hydrostatics(ship_case(c).scenario, heels_deg);
    for (const auto& path : outputs) io::write_righting_arm_csv(path, result.righting_arms);
    return Computed{io::hydrostatics_dataset(result), {}};
  });
}

py::dict run_raos(const Case& c, const Paths& outputs, std::optional<double> wamit_ulen) {
  return run_released([&] {
    const auto input = ship_case(c);
    const auto result = scenario::raos(input.scenario);
    Computed out{io::rao_dataset(result), result.ship.model ? result.ship.model->warnings() : std::vector<std::string>{}};
    out.warnings.insert(out.warnings.end(), result.warnings.begin(), result.warnings.end());
    const auto written = io::write_rao_files(outputs, result, wamit_ulen.value_or(input.wamit_ulen));
    out.warnings.insert(out.warnings.end(), written.notes.begin(), written.notes.end());
    return out;
  });
}

py::dict run_sea_statistics(const Case& c, const Paths& outputs) {
  return run_released([&] {
    const auto result = scenario::sea_statistics(ship_case(c).scenario);
    for (const auto& path : outputs) {
      io::write_sea_csv(path, result.results);
      io::write_sea_spectra_csv(io::sea_spectra_csv_path(path), result.results);
    }
    return Computed{io::sea_statistics_dataset(result), result.warnings};
  });
}

py::dict run_simulate(const Case& c, const Paths& outputs) {
  return run_released([&] {
    const auto result = scenario::simulate(ship_case(c).scenario);
    Computed out{io::ship_simulation_dataset(result), result.warnings};
    for (const auto& path : outputs) {
      if (path.extension() == ".nc") {
        io::write_netcdf(path, out.dataset);
        continue;
      }
      io::write_ship_timeseries_csv(path, result);
      io::write_ship_summary_csv(io::ship_summary_csv_path(path), result);
      io::write_ship_peaks_csv(io::ship_peaks_csv_path(path), result);
    }
    return out;
  });
}

}  // namespace

PYBIND11_MODULE(_seastrip, m) {
  m.doc() = "seastrip's compiled analyses (use the package seastrip, which returns xarray Datasets)";
  static py::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
  static py::exception<NumericalError> numerical_error(m, "NumericalError", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      py::list issues;
      for (const auto& i : e.issues()) {
        py::dict d;
        d["source"] = i.source;
        d["line"] = i.line;
        d["field"] = i.field;
        d["value"] = i.value;
        d["rule"] = i.rule;
        d["message"] = i.to_string();
        issues.append(d);
      }
      py::object error = py::reinterpret_borrow<py::object>(input_error.ptr())(py::str(e.what()));
      error.attr("issues") = issues;
      PyErr_SetObject(input_error.ptr(), error.ptr());
    } catch (const NumericalError& e) {
      numerical_error(e.what());
    }
  });
  m.def("version", [] { return std::string(version()); });
  m.def("git_describe", [] { return std::string(git_describe()); });
  py::class_<Case>(m, "Case", "a case as TOML text, with the name and folder its file names are relative to")
      .def(py::init(&make_case), py::arg("text"), py::arg("source"), py::arg("base_directory"), py::arg("from_file"));
  m.def("hydro2d", &run_hydro2d, py::arg("case"), py::arg("outputs"));
  m.def("motions2d", &run_motions2d, py::arg("case"), py::arg("outputs"));
  m.def("simulate2d", &run_simulate2d, py::arg("case"), py::arg("outputs"));
  m.def("hydrostatics", &run_hydrostatics, py::arg("case"), py::arg("heels_deg"), py::arg("outputs"));
  m.def("raos", &run_raos, py::arg("case"), py::arg("outputs"), py::arg("wamit_ulen") = py::none());
  m.def("sea_statistics", &run_sea_statistics, py::arg("case"), py::arg("outputs"));
  m.def("simulate", &run_simulate, py::arg("case"), py::arg("outputs"));
}
