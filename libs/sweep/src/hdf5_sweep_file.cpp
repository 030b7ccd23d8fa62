// The HDF5 module (hdf5_module.h), libergon-sweep-hdf5.so: a sweep's results in one HDF5 file
// and reading them back (the layout: hdf5_sweep_file.h, docs/sweeps.md). Everything here is
// internal but the entry point, which the loader asks for the functions.

#include <fcntl.h>
#include <hdf5.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>

#include "ergon/base/error.h"
#include "ergon/ipc/message.h"
#include "ergon/sweep/csv_compare.h"
#include "ergon/sweep/sweep_summary.h"
#include "hdf5_module.h"

namespace ergon::sweep {

namespace {

// A sweep's results written into DIR/sweep.h5.partial, renamed DIR/sweep.h5 by finish().
class Hdf5SweepFile : public SweepOutput {
 public:
  Hdf5SweepFile(const std::string& dir, const Sweep& sweep);
  ~Hdf5SweepFile() override;
  Hdf5SweepFile(const Hdf5SweepFile&) = delete;
  Hdf5SweepFile& operator=(const Hdf5SweepFile&) = delete;
  std::string resultFile() const override { return file_; }
  std::optional<std::string> completedRow(const Sweep& sweep, int index) const override;
  void write(const RunRecord& record, const std::string& row) const override;
  void finish(const Sweep& sweep, const std::vector<std::string>& rows) const override;

 private:
  std::string file_;     ///< DIR/sweep.h5
  std::string partial_;  ///< DIR/sweep.h5.partial, renamed to file_ by finish()
  mutable std::mutex lock_;
  mutable std::int64_t handle_ = -1;  ///< the open file (an hid_t), -1 once closed
  mutable bool finished_ = false;
};

static_assert(sizeof(hid_t) == sizeof(std::int64_t), "an hid_t is kept as an int64_t");

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// An HDF5 identifier closed at the end of its scope; a negative one is an error naming the
// file and what could not be done.
class Id {
 public:
  Id(hid_t id, herr_t (*close)(hid_t), const std::string& file, const std::string& what)
      : id_(id), close_(close) {
    if (id_ < 0) throw InputError(file + ": HDF5: cannot " + what);
  }
  ~Id() { close_(id_); }
  Id(const Id&) = delete;
  Id& operator=(const Id&) = delete;
  hid_t get() const { return id_; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

// A failed HDF5 call (a negative status) as an error naming the file.
void check(herr_t status, const std::string& file, const std::string& what) {
  if (status < 0) throw InputError(file + ": HDF5: cannot " + what);
}

// The variable-length UTF-8 string type.
hid_t newStringType() {
  const hid_t type = H5Tcopy(H5T_C_S1);
  if (type >= 0 && (H5Tset_size(type, H5T_VARIABLE) < 0 || H5Tset_cset(type, H5T_CSET_UTF8) < 0)) {
    H5Tclose(type);
    return -1;
  }
  return type;
}

// Attribute `name` of `object`: the texts as a 1-D array of strings.
void writeStrings(hid_t object, const char* name, const std::vector<std::string>& texts,
                  const std::string& file) {
  const hsize_t n = texts.size();
  const Id space(H5Screate_simple(1, &n, nullptr), H5Sclose, file, "make a dataspace");
  const Id type(newStringType(), H5Tclose, file, "make a string type");
  const Id attribute(H5Acreate2(object, name, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
                     H5Aclose, file, std::string("write the attribute ") + name);
  std::vector<const char*> pointers;
  for (const auto& t : texts)
    pointers.push_back(t.c_str());
  check(H5Awrite(attribute.get(), type.get(), pointers.data()), file,
        std::string("write the attribute ") + name);
}

// "run-000042" for index 41.
std::string runName(int index) {
  char name[32];
  std::snprintf(name, sizeof name, "run-%06d", index + 1);
  return name;
}

// A number field of a summary line: empty is NaN.
double numberField(const std::string& text) {
  return text.empty() ? kNaN : std::strtod(text.c_str(), nullptr);
}

// Makes sure what was written to `path` is on disk (before it is renamed into place).
void syncFile(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

Hdf5SweepFile::Hdf5SweepFile(const std::string& dir, const Sweep& sweep)
    : file_(dir + "/sweep.h5"), partial_(dir + "/sweep.h5.partial") {
  if (dir.empty()) throw InputError("--out: give the sweep's directory");
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError("--out " + dir + ": cannot create the directory: " + ec.message());
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors are thrown, not printed
  handle_ = H5Fcreate(partial_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (handle_ < 0) throw InputError(partial_ + ": HDF5: cannot create the file");
  try {
    const Id runs(H5Gcreate2(handle_, "runs", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose,
                  partial_, "make the group /runs");
    writeStrings(handle_, "model", {sweep.modelFile()}, partial_);
    writeStrings(handle_, "varied", sweep.plan().names, partial_);
  } catch (...) {
    H5Fclose(handle_);
    handle_ = -1;
    std::filesystem::remove(partial_, ec);
    throw;
  }
}

Hdf5SweepFile::~Hdf5SweepFile() {
  if (handle_ >= 0) H5Fclose(handle_);
  std::error_code ec;
  if (!finished_) std::filesystem::remove(partial_, ec);
}

std::optional<std::string> Hdf5SweepFile::completedRow(const Sweep&, int) const {
  return std::nullopt;
}

void Hdf5SweepFile::write(const RunRecord& record, const std::string&) const {
  if (!record.hasCsv) return;  // refused before it ran: only its summary line
  const std::string name = "runs/" + runName(record.index);
  const sim::ResultTable table = parseCsvTable(record.csv, name);
  const hsize_t dims[2] = {table.rows.size(), table.columns.size()};
  std::vector<double> values;
  values.reserve(dims[0] * dims[1]);
  for (const auto& row : table.rows)
    values.insert(values.end(), row.begin(), row.end());

  std::lock_guard<std::mutex> guard(lock_);
  const Id space(H5Screate_simple(2, dims, nullptr), H5Sclose, partial_, "make a dataspace");
  const Id data(H5Dcreate2(handle_, name.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT,
                           H5P_DEFAULT, H5P_DEFAULT),
                H5Dclose, partial_, "make the dataset /" + name);
  if (!values.empty())
    check(H5Dwrite(data.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()),
          partial_, "write /" + name);
  writeStrings(data.get(), "columns", table.columns, partial_);
}

void Hdf5SweepFile::finish(const Sweep& sweep, const std::vector<std::string>& rows) const {
  // The summary's fields, each 8 bytes: run and steps (int64), the values, finals, minima and
  // maxima (double), status and message (strings).
  enum class Kind { Integer, Number, Text };
  std::vector<std::pair<std::string, Kind>> fields = {{"run", Kind::Integer}};
  for (const auto& n : sweep.plan().names)
    fields.emplace_back(n, Kind::Number);
  fields.emplace_back("status", Kind::Text);
  fields.emplace_back("steps", Kind::Integer);
  for (const auto& c : sweep.columns())
    for (const char* s : {"_final", "_min", "_max"})
      fields.emplace_back(c + s, Kind::Number);
  fields.emplace_back("message", Kind::Text);
  const size_t width = 8 * fields.size();

  std::lock_guard<std::mutex> guard(lock_);
  const Id text(newStringType(), H5Tclose, partial_, "make a string type");
  const Id type(H5Tcreate(H5T_COMPOUND, width), H5Tclose, partial_, "make the summary's type");
  for (size_t k = 0; k < fields.size(); ++k) {
    const hid_t member = fields[k].second == Kind::Integer  ? H5T_NATIVE_INT64
                         : fields[k].second == Kind::Number ? H5T_NATIVE_DOUBLE
                                                            : text.get();
    check(H5Tinsert(type.get(), fields[k].first.c_str(), 8 * k, member), partial_,
          "add the summary field " + fields[k].first);
  }

  // The lines as records.
  std::vector<unsigned char> bytes(width * rows.size());
  std::vector<std::string> texts;
  texts.reserve(2 * rows.size());
  for (size_t r = 0; r < rows.size(); ++r) {
    const std::vector<std::string> line = splitSummaryLine(rows[r], fields.size());
    ERGON_ASSERT(line.size() == fields.size());
    for (size_t k = 0; k < fields.size(); ++k) {
      unsigned char* slot = bytes.data() + r * width + 8 * k;
      std::string field = line[k];
      if (fields[k].second == Kind::Text) {
        texts.push_back(std::move(field));
        const char* p = texts.back().c_str();
        std::memcpy(slot, &p, sizeof p);
      } else if (fields[k].second == Kind::Integer) {
        const std::int64_t v = field.empty() ? -1 : std::strtoll(field.c_str(), nullptr, 10);
        std::memcpy(slot, &v, sizeof v);
      } else {
        const double v = numberField(field);
        std::memcpy(slot, &v, sizeof v);
      }
    }
  }
  {
    const hsize_t n = rows.size();
    const Id space(H5Screate_simple(1, &n, nullptr), H5Sclose, partial_, "make a dataspace");
    const Id data(H5Dcreate2(handle_, "summary", type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT,
                             H5P_DEFAULT),
                  H5Dclose, partial_, "make the dataset /summary");
    if (n > 0)
      check(H5Dwrite(data.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, bytes.data()), partial_,
            "write /summary");
  }

  // Closed, on disk, then in place.
  check(H5Fclose(handle_), partial_, "close the file");
  handle_ = -1;
  syncFile(partial_);
  std::error_code ec;
  std::filesystem::rename(partial_, file_, ec);
  if (ec) throw InputError(file_ + ": cannot rename " + partial_ + " to it: " + ec.message());
  finished_ = true;
}

// The open file `file` for reading; InputError naming it when it is not an HDF5 file.
hid_t openForReading(const std::string& file) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors are thrown, not printed
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) throw InputError(file + ": cannot open it as an HDF5 file");
  return f;
}

// Strings read through `type` (variable-length) into texts, the HDF5 memory freed.
std::vector<std::string> takeStrings(std::vector<char*>& pointers) {
  std::vector<std::string> texts;
  for (char* p : pointers) {
    texts.emplace_back(p ? p : "");
    H5free_memory(p);
  }
  return texts;
}

// One field of every record of the compound dataset `data`, as doubles or as strings.
std::vector<double> readNumberField(hid_t data, std::size_t n, const std::string& field,
                                    const std::string& file) {
  const Id type(H5Tcreate(H5T_COMPOUND, sizeof(double)), H5Tclose, file, "read /summary");
  check(H5Tinsert(type.get(), field.c_str(), 0, H5T_NATIVE_DOUBLE), file, "read /summary");
  std::vector<double> values(n);
  if (n > 0)
    check(H5Dread(data, type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), file,
          "read the field " + field + " of /summary");
  return values;
}
std::vector<std::string> readTextField(hid_t data, std::size_t n, const std::string& field,
                                       const std::string& file) {
  const Id text(newStringType(), H5Tclose, file, "make a string type");
  const Id type(H5Tcreate(H5T_COMPOUND, sizeof(char*)), H5Tclose, file, "read /summary");
  check(H5Tinsert(type.get(), field.c_str(), 0, text.get()), file, "read /summary");
  std::vector<char*> pointers(n, nullptr);
  if (n > 0)
    check(H5Dread(data, type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, pointers.data()), file,
          "read the field " + field + " of /summary");
  return takeStrings(pointers);
}

SweepSummary readSummary(const std::string& dir, const std::string& file) {
  const Id f(openForReading(file), H5Fclose, file, "open it");
  if (H5Lexists(f.get(), "summary", H5P_DEFAULT) <= 0)
    throw InputError(file + ": no /summary (not a sweep's file, or a sweep that did not end)");
  const Id data(H5Dopen2(f.get(), "summary", H5P_DEFAULT), H5Dclose, file, "open /summary");
  const Id type(H5Dget_type(data.get()), H5Tclose, file, "read /summary's type");
  const Id space(H5Dget_space(data.get()), H5Sclose, file, "read /summary's size");
  if (H5Tget_class(type.get()) != H5T_COMPOUND)
    throw InputError(file + ": /summary is not a table");
  const auto n = static_cast<std::size_t>(H5Sget_simple_extent_npoints(space.get()));

  // Each field into summary.csv's text: integers as integers (steps -1 empty), numbers in
  // their shortest exact text (NaN empty), strings as they are.
  SweepSummary s;
  s.dir = dir;
  s.hdf5 = file;
  s.rows.assign(n, {});
  const int members = H5Tget_nmembers(type.get());
  for (int m = 0; m < members; ++m) {
    char* raw = H5Tget_member_name(type.get(), static_cast<unsigned>(m));
    const std::string name = raw ? raw : "";
    H5free_memory(raw);
    s.columns.push_back(name);
    const H5T_class_t kind = H5Tget_member_class(type.get(), static_cast<unsigned>(m));
    if (kind == H5T_STRING) {
      std::vector<std::string> texts = readTextField(data.get(), n, name, file);
      for (std::size_t r = 0; r < n; ++r)
        s.rows[r].push_back(std::move(texts[r]));
      continue;
    }
    const std::vector<double> values = readNumberField(data.get(), n, name, file);
    for (std::size_t r = 0; r < n; ++r) {
      std::string text;
      if (kind == H5T_INTEGER) {
        if (!(name == "steps" && values[r] < 0)) text = std::to_string(std::llround(values[r]));
      } else if (!std::isnan(values[r])) {
        ipc::appendNumber(text, values[r]);
      }
      s.rows[r].push_back(std::move(text));
    }
  }
  const auto status = std::find(s.columns.begin(), s.columns.end(), "status");
  if (s.columns.empty() || s.columns.front() != "run" || status == s.columns.end() ||
      s.columns.back() != "message")
    throw InputError(file +
                     ": /summary is not a sweep's summary (expected run,<names>,status,"
                     "...,message)");
  s.varied.assign(s.columns.begin() + 1, status);
  return s;
}

bool hasRun(const std::string& file, int run) {
  const Id f(openForReading(file), H5Fclose, file, "open it");
  const std::string name = "runs/" + runName(run - 1);
  return H5Lexists(f.get(), "runs", H5P_DEFAULT) > 0 &&
         H5Lexists(f.get(), name.c_str(), H5P_DEFAULT) > 0;
}

sim::ResultTable readRun(const std::string& file, int run) {
  const Id f(openForReading(file), H5Fclose, file, "open it");
  const std::string name = "runs/" + runName(run - 1);
  if (!hasRun(file, run))
    throw InputError(file + ": no /" + name + " (run " + std::to_string(run) + " has no samples)");
  const Id data(H5Dopen2(f.get(), name.c_str(), H5P_DEFAULT), H5Dclose, file, "open /" + name);
  const Id space(H5Dget_space(data.get()), H5Sclose, file, "read /" + name + "'s size");
  hsize_t dims[2] = {0, 0};
  if (H5Sget_simple_extent_ndims(space.get()) != 2)
    throw InputError(file + ": /" + name + " is not a table of samples");
  H5Sget_simple_extent_dims(space.get(), dims, nullptr);
  sim::ResultTable table;
  {
    const Id attribute(H5Aopen(data.get(), "columns", H5P_DEFAULT), H5Aclose, file,
                       "read the columns of /" + name);
    const Id attributeSpace(H5Aget_space(attribute.get()), H5Sclose, file, "read the columns");
    const Id text(newStringType(), H5Tclose, file, "make a string type");
    std::vector<char*> pointers(
        static_cast<std::size_t>(H5Sget_simple_extent_npoints(attributeSpace.get())), nullptr);
    check(H5Aread(attribute.get(), text.get(), pointers.data()), file,
          "read the columns of /" + name);
    table.columns = takeStrings(pointers);
  }
  if (table.columns.size() != dims[1])
    throw InputError(file + ": /" + name + " has " + std::to_string(dims[1]) + " columns and " +
                     std::to_string(table.columns.size()) + " column names");
  std::vector<double> values(dims[0] * dims[1]);
  if (!values.empty())
    check(H5Dread(data.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()),
          file, "read /" + name);
  for (std::size_t i = 0; i < dims[0]; ++i)
    table.rows.emplace_back(values.begin() + static_cast<std::ptrdiff_t>(i * dims[1]),
                            values.begin() + static_cast<std::ptrdiff_t>((i + 1) * dims[1]));
  return table;
}

std::unique_ptr<SweepOutput> open(const std::string& dir, const Sweep& sweep) {
  return std::make_unique<Hdf5SweepFile>(dir, sweep);
}

}  // namespace

}  // namespace ergon::sweep

// The module's entry point (hdf5_module.h): the functions above.
extern "C" __attribute__((visibility("default"))) const ergon::sweep::Hdf5Module*
ergonSweepHdf5Module() {
  static const ergon::sweep::Hdf5Module module{ergon::sweep::open, ergon::sweep::readSummary,
                                               ergon::sweep::readRun, ergon::sweep::hasRun};
  return &module;
}
