// app/checkpoint_file: see checkpoint_file.hpp. The engine names its arrays
// (particle fields, list, histories); this file stores every one of them
// under its name, so a new engine array needs no change here.
#include "app/checkpoint_file.hpp"

#include <cmath>

#include "core/error.hpp"
#include "io/array_bundle.hpp"
#include "io/hdf5_file.hpp"

namespace tumble::app {
namespace {

// HDF5 and checksum failures: the file is damaged, which is the user's to
// know about (exit 2), not an internal error.
InputError damaged(const std::string& path, const std::exception& e) {
  return InputError(std::string(e.what()) + " (" + path + " is damaged or not a tumble checkpoint)");
}

// A changed or damaged value of a readable file.
InputError changed(const std::string& path, const std::string& what) {
  return InputError("checkpoint " + path + ": " + what + " (the file was changed or damaged)");
}

// A time attribute must be a time: a NaN or a negative one would make a run
// loop forever or never, or a checkpoint look older or newer than it is.
void require_time(const std::string& path, const char* name, double t) {
  if (!std::isfinite(t) || t < 0)
    throw changed(path, std::string("attribute '") + name + "' = " + std::to_string(t) + " is not a time");
}

// The checkpoint and progress of a bundle read from `path`.
SimulationCheckpoint checkpoint_of(const std::string& path, const io::ArrayBundle& b, RunProgress& progress) {
  SimulationCheckpoint c;
  const std::int64_t n = b.int64_attribute("n");
  if (n < 0 || n > std::int64_t(1) << 31)
    throw InputError("checkpoint " + path + ": attribute 'n' = " + std::to_string(n) + " is not a particle count");
  c.n = static_cast<int>(n);
  for (const auto& [name, t] : b.double_arrays) c.arrays.reals[name] = NamedTable<double>{t.values, t.cols};
  for (const auto& [name, t] : b.int32_arrays) c.arrays.int32s[name] = NamedTable<std::int32_t>{t.values, t.cols};
  for (const auto& [name, t] : b.int64_arrays) c.arrays.int64s[name] = NamedTable<std::int64_t>{t.values, t.cols};
  c.time = b.double_attribute("time");
  c.step = b.int64_attribute("step");
  c.list_builds = b.int64_attribute("list_builds");
  progress.phase = b.string_attribute("phase");
  progress.rotation_start = b.double_attribute("rotation_start");
  require_time(path, "time", c.time);
  if (c.step < 0) throw changed(path, "attribute 'step' = " + std::to_string(c.step) + " is negative");
  if (c.list_builds < 0)
    throw changed(path, "attribute 'list_builds' = " + std::to_string(c.list_builds) + " is negative");
  require_time(path, "rotation_start", progress.rotation_start);
  progress.case_text = b.string_attribute("case");
  progress.backend = b.string_attribute("backend");
  const auto mixing = b.string_attributes.find("mixing_csv");
  progress.has_mixing = mixing != b.string_attributes.end();
  progress.mixing_csv = progress.has_mixing ? mixing->second : std::string();
  const auto drive = b.string_attributes.find("drive_csv");
  progress.has_drive = drive != b.string_attributes.end();
  progress.drive_csv = progress.has_drive ? drive->second : std::string();
  return c;
}

}  // namespace

void write_checkpoint(const std::string& path, const SimulationCheckpoint& c, const RunProgress& progress) {
  io::ArrayBundle b;
  for (const auto& [name, t] : c.arrays.reals) b.set_doubles(name, t.values, t.cols);
  for (const auto& [name, t] : c.arrays.int32s) b.set_int32s(name, t.values, t.cols);
  for (const auto& [name, t] : c.arrays.int64s) b.set_int64s(name, t.values, t.cols);
  b.double_attributes["time"] = c.time;
  b.double_attributes["rotation_start"] = progress.rotation_start;
  b.int64_attributes["step"] = c.step;
  b.int64_attributes["list_builds"] = c.list_builds;
  b.int64_attributes["n"] = c.n;
  b.string_attributes["phase"] = progress.phase;
  b.string_attributes["case"] = progress.case_text;
  b.string_attributes["backend"] = progress.backend;
  b.string_attributes["mixing_csv"] = progress.mixing_csv;
  b.string_attributes["drive_csv"] = progress.drive_csv;
  b.string_attributes["format"] = "tumble checkpoint 1";
  // A Fletcher-32 checksum per chunk of every dataset: a flipped bit or a
  // torn chunk makes the read fail instead of restoring wrong numbers.
  io::BundleWriteOptions options;
  options.checksum = true;
  io::write_bundle(path, b, options);
}

SimulationCheckpoint read_checkpoint(const std::string& path, RunProgress& progress) {
  io::ArrayBundle b;
  try {
    b = io::read_bundle(path, "checkpoint");
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw damaged(path, e);
  }
  // A readable file missing an attribute, or holding one of another type,
  // is a damaged one too (found by tests/fuzz/checkpoint_reader_fuzz).
  try {
    return checkpoint_of(path, b, progress);
  } catch (const InputError&) {
    throw;
  } catch (const std::runtime_error& e) {
    throw damaged(path, e);
  }
}

double checkpoint_time(const std::string& path) {
  double t = 0;
  try {
    t = io::hdf5::File::open_read(path, "checkpoint " + path).read_double_attribute("time");
  } catch (const std::exception& e) {
    throw damaged(path, e);
  }
  require_time(path, "time", t);  // which of two checkpoints is the later is decided on it
  return t;
}

}  // namespace tumble::app
