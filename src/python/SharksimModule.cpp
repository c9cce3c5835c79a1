// _sharksim: the compiled half of the Python module (src/python/sharksim/__init__.py turns its
// arrays into pandas DataFrames). Thin over core: the same loader, QC and formatting as the
// command line, with the GIL released while core works.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstddef>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "ModuleOptions.h"
#include "core/Version.h"
#include "core/batch/BatchRunner.h"
#include "core/batch/BatchSummaryCsv.h"
#include "core/shark/SharkMesh.h"
#include "core/sim/KinematicsCsv.h"
#include "core/sim/KinematicsRow.h"
#include "core/sim/KinematicsTimes.h"
#include "core/sim/Simulation.h"
#include "core/sim/TrackLoader.h"
#include "core/track/InfoJson.h"
#include "core/track/QcCsv.h"
#include "core/track/QcFlags.h"
#include "core/track/QcWarnings.h"
#include "core/track/ReadError.h"

namespace py = pybind11;

namespace sharksim::python {
namespace {

const char* coordinateName(CoordinateKind kind) {
  return kind == CoordinateKind::Geographic ? "lon/lat" : "local metres";
}

const char* timeName(TimeKind kind) {
  return kind == TimeKind::UtcDateTime ? "utc" : "seconds";
}

py::dict fileHead(const TrackFile& file) {
  py::dict head;
  head["path"] = file.path;
  head["format"] = file.format;
  head["coordinates"] = coordinateName(file.coordinates);
  head["time_kind"] = timeName(file.time_kind);
  head["time_decimals"] = file.time_decimals;
  head["has_depth"] = file.has_depth;
  py::list skipped;
  for (const SkippedRow& row : file.skipped_rows)
    skipped.append(py::make_tuple(row.line, row.message));
  head["skipped_rows"] = skipped;
  return head;
}

// A column of the fixes themselves, without a copy: a strided view into the Fix array, kept
// alive by `owner` (the loaded file).
template <class T>
py::array_t<T> fixColumn(const FixVector& fixes, const T* first, const py::object& owner) {
  const std::vector<py::ssize_t> shape{static_cast<py::ssize_t>(fixes.size())};
  const std::vector<py::ssize_t> strides{static_cast<py::ssize_t>(sizeof(Fix))};
  py::array_t<T> column(shape, strides, first, owner);
  py::detail::array_proxy(column.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return column;
}

// read(): every individual's fixes as read.
py::dict readFile(const std::string& path, const py::dict& keywords) {
  const ModuleOptions options = moduleOptions(keywords);
  auto file = std::make_shared<TrackFile>();
  {
    py::gil_scoped_release release;
    *file = loadTrackFile(path, options.analysis);
  }
  py::dict out = fileHead(*file);
  // The capsule owns one reference to the file; every array view holds the capsule.
  auto* keep = new std::shared_ptr<TrackFile>(file);
  const py::capsule owner(keep,
                          [](void* p) { delete static_cast<std::shared_ptr<TrackFile>*>(p); });
  py::list individuals;
  for (std::size_t i = 0; i < file->individuals.size(); ++i) {
    const Track& track = file->individuals[i];
    if (!options.individual.empty() && track.individual != options.individual) continue;
    py::dict columns;
    const FixVector& fixes = track.fixes;
    const Fix* base = fixes.empty() ? nullptr : &fixes[0];
    static const Fix kEmpty{};
    const Fix& f = base ? *base : kEmpty;
    columns["row"] = fixColumn<std::uint32_t>(fixes, &f.row, owner);
    columns["time_s"] = fixColumn<double>(fixes, &f.time_s, owner);
    // A lon/lat file's metres come from geo-referencing each individual (qc()); as read, its
    // x and y are not positions, so they are left out.
    if (file->coordinates == CoordinateKind::Geographic) {
      columns["lon"] = fixColumn<double>(fixes, &f.lon_deg, owner);
      columns["lat"] = fixColumn<double>(fixes, &f.lat_deg, owner);
    } else {
      columns["x_m"] = fixColumn<double>(fixes, &f.x_m, owner);
      columns["y_m"] = fixColumn<double>(fixes, &f.y_m, owner);
    }
    columns["z_m"] = fixColumn<double>(fixes, &f.z_m, owner);
    if (track.hasStations()) {
      py::list stations;
      for (std::size_t k = 0; k < fixes.size(); ++k)
        stations.append(track.station_names[track.station_of_fix[k]]);
      columns["station"] = stations;
    }
    py::dict individual;
    individual["id"] = track.individual;
    individual["columns"] = columns;
    individuals.append(individual);
  }
  if (!options.individual.empty() && individuals.empty()) {
    selectIndividual(*file, options.individual);  // throws, listing the ids
  }
  out["individuals"] = individuals;
  return out;
}

template <class T>
py::array_t<T> newColumn(std::size_t n) {
  return py::array_t<T>(static_cast<py::ssize_t>(n));
}

// One QC table's columns, as numbers: the QC CSV's (qc_csv.md) at full precision, with the
// flags as their bits and the station as a code into `station_names`; the package turns those
// into the CSV's texts once per distinct value (a million Python strings cost more than the
// whole QC).
py::dict qcColumns(const QcTable& table) {
  const std::size_t n = table.size();
  auto time_s = newColumn<double>(n), t_s = newColumn<double>(n), x = newColumn<double>(n),
       y = newColumn<double>(n), z = newColumn<double>(n), lon = newColumn<double>(n),
       lat = newColumn<double>(n), speed = newColumn<double>(n);
  auto row = newColumn<std::uint32_t>(n), flag_bits = newColumn<std::uint32_t>(n);
  auto used = newColumn<bool>(n);
  auto station = newColumn<std::int32_t>(table.hasStations() ? n : 0);
  const bool geographic = table.coordinates == CoordinateKind::Geographic;
  {
    double *time = time_s.mutable_data(), *t = t_s.mutable_data(), *xs = x.mutable_data(),
           *ys = y.mutable_data(), *zs = z.mutable_data(), *lons = lon.mutable_data(),
           *lats = lat.mutable_data(), *v = speed.mutable_data();
    std::uint32_t *r = row.mutable_data(), *bits = flag_bits.mutable_data();
    bool* u = used.mutable_data();
    std::int32_t* codes = table.hasStations() ? station.mutable_data() : nullptr;
    py::gil_scoped_release release;  // the pointers first: taking them may raise
    for (std::size_t i = 0; i < n; ++i) {
      const Fix& f = table.fixes[i];
      const bool has_position = (f.flags & kInvalid) == 0;
      r[i] = f.row;
      time[i] = f.time_s;
      t[i] = table.t_s(i);
      xs[i] = has_position ? f.x_m : NAN;
      ys[i] = has_position ? f.y_m : NAN;
      zs[i] = f.z_m;
      lons[i] = geographic ? f.lon_deg : NAN;
      lats[i] = geographic ? f.lat_deg : NAN;
      v[i] = table.speed_m_s[i];
      u[i] = table.used[i] != 0;
      bits[i] = f.flags;
      if (codes) codes[i] = static_cast<std::int32_t>(table.station_of_fix[i]);
    }
  }
  py::dict columns;
  columns["row"] = row;
  columns["time_s"] = time_s;
  columns["t_s"] = t_s;
  columns["x_m"] = x;
  columns["y_m"] = y;
  columns["z_m"] = z;
  columns["lon"] = lon;
  columns["lat"] = lat;
  columns["speed_m_s"] = speed;
  columns["flag_bits"] = flag_bits;
  columns["used"] = used;
  if (table.hasStations()) {
    columns["station_codes"] = station;
    columns["station_names"] = table.station_names;
  }
  return columns;
}

// The individuals asked for: the one named, or every one.
std::vector<std::size_t> chosenIndividuals(const TrackFile& file, const ModuleOptions& options) {
  std::vector<std::size_t> indices;
  if (options.individual.empty()) {
    for (std::size_t i = 0; i < file.individuals.size(); ++i) indices.push_back(i);
  } else {
    indices.push_back(selectIndividual(file, options.individual));
  }
  return indices;
}

// The file read into `file` and the QC tables of the individuals asked for, without the GIL.
std::vector<QcTable> analysedTables(const std::string& path, const ModuleOptions& options,
                                    TrackFile& file) {
  py::gil_scoped_release release;
  file = loadTrackFile(path, options.analysis);
  std::vector<QcTable> tables;
  for (std::size_t i : chosenIndividuals(file, options))
    tables.push_back(takeAndAnalyseIndividual(file, i, options.analysis));
  return tables;
}

// qc(): every individual (or the one asked for) through the same QC as `sharksim-cli qc`.
py::dict qcFile(const std::string& path, const py::dict& keywords) {
  const ModuleOptions options = moduleOptions(keywords);
  TrackFile file;
  const std::vector<QcTable> tables = analysedTables(path, options, file);
  py::dict out = fileHead(file);
  py::list individuals;
  for (const QcTable& table : tables) {
    py::dict individual;
    individual["id"] = table.individual;
    individual["columns"] = qcColumns(table);
    py::list warnings;
    for (const QcWarning& w : qcWarnings(table)) warnings.append(py::make_tuple(w.code, w.message));
    individual["warnings"] = warnings;
    individuals.append(individual);
  }
  out["individuals"] = individuals;
  return out;
}

// One individual's kinematics table as numbers: the columns of `sharksim-cli kinematics` at
// full precision (the CSV rounds them), from the same rows (KinematicsRow) the CSV is written
// from; the vertical state as its code into `vertical_names`.
py::dict kinematicsColumns(const Simulation& sim, const QcTable& table,
                           const std::vector<double>& times) {
  const std::size_t n = times.size();
  const bool geographic = table.coordinates == CoordinateKind::Geographic;
  // t_s .. pectoral_beta_deg and the epoch seconds (for the timestamps), then lon and lat.
  constexpr int kNumbers = 17;
  std::vector<py::array_t<double>> number;
  number.reserve(kNumbers + 2);
  for (int c = 0; c < kNumbers + 2; ++c) number.push_back(newColumn<double>(n));
  auto vertical = newColumn<std::int8_t>(n);
  auto illegal = newColumn<bool>(n);
  std::vector<double*> out;
  out.reserve(number.size());
  for (auto& column : number) out.push_back(column.mutable_data());
  std::int8_t* v = vertical.mutable_data();
  bool* bad = illegal.mutable_data();
  {
    py::gil_scoped_release release;
    const double body_length_m = sim.analysisOptions().body_length_m;
    TimeCurve::Cursor cursor;
    for (std::size_t i = 0; i < n; ++i) {
      const KinematicsRow row = kinematicsRowAt(sim, times[i], cursor);
      const PathState& s = row.state;
      const SharkPose& p = row.pose;
      const double values[kNumbers] = {times[i],
                                       s.marker,
                                       s.root.x,
                                       s.root.y,
                                       s.root.z,
                                       s.speed_m_s,
                                       s.speed_m_s / body_length_m,
                                       s.heading_deg,
                                       s.turn_deg,
                                       p.tail_beat_hz,
                                       p.tail_amplitude_bl,
                                       tailLateral_deg(p),
                                       p.body_pitch_deg,
                                       p.pectoral.alpha_deg,
                                       p.pectoral.centre_deg,
                                       p.pectoral.beta_deg,
                                       table.summary.start_time_s + times[i]};
      for (int c = 0; c < kNumbers; ++c) out[c][i] = values[c];
      const LonLat ll =
          geographic ? lonLatOf(table.geo_frame, s.root.x, s.root.y) : LonLat{NAN, NAN};
      out[kNumbers][i] = ll.lon_deg;
      out[kNumbers + 1][i] = ll.lat_deg;
      v[i] = static_cast<std::int8_t>(s.vertical);
      bad[i] = s.illegal;
    }
  }
  // The numbers' names are the CSV header's, in its order (the values above are in the order
  // the CSV writer writes them), without the columns that are not numbers here.
  py::dict columns;
  py::list header;
  int c = 0;
  std::istringstream names(kinematicsCsvHeader(table));
  for (std::string name; std::getline(names, name, ',');) {
    header.append(name);
    if (name != "vertical" && name != "illegal" && name != "timestamp" && name != "lon" &&
        name != "lat") {
      columns[name.c_str()] = number[c++];
    }
  }
  columns["header"] = header;
  columns["time_s"] = number[kNumbers - 1];
  columns["lon"] = number[kNumbers];
  columns["lat"] = number[kNumbers + 1];
  columns["vertical_codes"] = vertical;
  py::list vertical_names;  // in the codes' order
  for (VerticalState state :
       {VerticalState::Rising, VerticalState::Holding, VerticalState::Sinking}) {
    vertical_names.append(verticalStateName(state));
  }
  columns["vertical_names"] = vertical_names;
  columns["illegal"] = illegal;
  return columns;
}

// kinematics(): every individual (or the one asked for) sampled as `sharksim-cli kinematics`
// samples the one it is given, with the same default step, range and model.
py::dict kinematicsFile(const std::string& path, const py::dict& keywords) {
  const ModuleOptions options = moduleOptions(keywords, OptionSet::Kinematics);
  TrackFile file;
  const std::vector<QcTable> tables = analysedTables(path, options, file);
  py::dict out = fileHead(file);
  py::list individuals;
  SimulationOptions model = options.model;
  model.mesh_vertices = kMinSharkVertices;  // the table needs the rig, not a fine mesh
  for (const QcTable& table : tables) {
    std::unique_ptr<Simulation> sim;
    KinematicsSampling sampling;
    {
      py::gil_scoped_release release;
      sim = std::make_unique<Simulation>(table, model);
      sampling = kinematicsSampling(*sim, table, options.sampling);  // ValueError if bad
    }
    py::dict individual;
    individual["id"] = table.individual;
    individual["dt_s"] = sampling.dt_s;
    individual["columns"] = kinematicsColumns(*sim, table, sampling.times);
    individuals.append(individual);
  }
  out["individuals"] = individuals;
  return out;
}

// batch_files(): `sharksim-cli batch`'s work on these inputs, with their output names, on
// `threads` threads; summary.csv's rows for them, without the header, as text.
std::string batchFiles(const std::vector<std::string>& inputs,
                       const std::vector<std::string>& bases, const py::dict& keywords,
                       const std::string& out_dir, unsigned threads) {
  const ModuleOptions options = moduleOptions(keywords, OptionSet::Batch);
  BatchOptions batch;
  batch.analysis = options.analysis;
  batch.model = options.model;
  batch.sampling = options.sampling;
  batch.kinematics = options.kinematics;
  batch.out_dir = out_dir;
  py::gil_scoped_release release;
  std::ostringstream rows;
  writeBatchSummaryRows(rows, runBatch(inputs, bases, batch, threads));
  return rows.str();
}

// info(): what `sharksim-cli info --json` says of the file and of each individual (or of the
// one asked for), as JSON text for the package to load; without the command's own timings and
// memory figures, which describe that process.
std::string infoFile(const std::string& path, const py::dict& keywords) {
  const ModuleOptions options = moduleOptions(keywords);
  py::gil_scoped_release release;
  TrackFile file = loadTrackFile(path, options.analysis);
  nlohmann::json j = infoFileJson(file);
  j["individuals"] = nlohmann::json::array();
  for (std::size_t i : chosenIndividuals(file, options)) {
    j["individuals"].push_back(
        infoIndividualJson(takeAndAnalyseIndividual(file, i, options.analysis)));
  }
  // Ids and names are bytes from the file: what is not UTF-8 becomes U+FFFD, as in the CLI.
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace
}  // namespace sharksim::python

PYBIND11_MODULE(_sharksim, m) {
  using namespace sharksim;
  m.doc() = "SharkSim's core: reading, geo-referencing and quality control of animal tracks";
  m.attr("__version__") = SHARKSIM_VERSION;
  // ValueError, so `except ValueError` catches it too; carries where the input is wrong.
  static py::exception<ReadError> read_error(m, "ReadError", PyExc_ValueError);
  // pybind11's translator type takes the pointer by value.
  // NOLINTNEXTLINE(performance-unnecessary-value-param)
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ReadError& e) {
      py::object error = py::reinterpret_borrow<py::object>(read_error.ptr())(e.what());
      error.attr("path") = e.path();
      error.attr("line") = e.line();
      error.attr("column") = e.column();
      error.attr("detail") = e.detail();
      PyErr_SetObject(read_error.ptr(), error.ptr());
    }
  });
  m.def("read_file", &python::readFile, py::arg("path"), py::arg("options"));
  m.def("qc_file", &python::qcFile, py::arg("path"), py::arg("options"));
  m.def("info_file", &python::infoFile, py::arg("path"), py::arg("options"));
  m.def("kinematics_file", &python::kinematicsFile, py::arg("path"), py::arg("options"));
  m.def("batch_inputs", &batchInputs, py::arg("files_or_dirs"));
  m.def("output_bases", &outputBases, py::arg("inputs"));
  m.def("batch_files", &python::batchFiles, py::arg("inputs"), py::arg("bases"), py::arg("options"),
        py::arg("out_dir"), py::arg("threads"));
  m.def("batch_summary_header", &batchSummaryCsvHeader);
  // The QC CSV's text for a set of flag bits ("speed;gap_before", "" for none).
  m.def("flag_names", &qcFlagList, py::arg("bits"));
  // A time as the QC CSV writes it, for a file whose times are `time_kind` with `decimals`.
  m.def(
      "format_time",
      [](double time_s, const std::string& time_kind, int decimals) {
        return formatTrackTime(
            time_s, time_kind == "utc" ? TimeKind::UtcDateTime : TimeKind::Seconds, decimals);
      },
      py::arg("time_s"), py::arg("time_kind"), py::arg("decimals"));
}
