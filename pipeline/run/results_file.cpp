#include "pipeline/run/results_file.hpp"

#include "pipeline/files/atomic_file.hpp"

#include "pipeline/version.hpp"

#include <hdf5.h>

#include <algorithm>
#include <cstdint>
#include <ctime>
#include <stdexcept>
#include <limits>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

namespace cvs {
namespace {

constexpr const char* units_system_text = "SI unless a channel's unit attribute says otherwise";

// ---------------------------------------------------------------------------
// Error handling
// ---------------------------------------------------------------------------

// Turns HDF5's automatic error-stack printing off for a scope; errors become exceptions instead.
class QuietHdf5Errors {
 public:
  QuietHdf5Errors() {
    H5Eget_auto2(H5E_DEFAULT, &saved_function_, &saved_data_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~QuietHdf5Errors() { H5Eset_auto2(H5E_DEFAULT, saved_function_, saved_data_); }
  QuietHdf5Errors(const QuietHdf5Errors&) = delete;
  QuietHdf5Errors& operator=(const QuietHdf5Errors&) = delete;

 private:
  H5E_auto2_t saved_function_ = nullptr;
  void* saved_data_ = nullptr;
};

// The most specific description on the current HDF5 error stack, or "" when it is empty.
std::string innermost_hdf5_error() {
  std::string description;
  auto take_first = [](unsigned position, const H5E_error2_t* error, void* data) -> herr_t {
    if (position == 0 && error->desc != nullptr) *static_cast<std::string*>(data) = error->desc;
    return 0;
  };
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, take_first, &description);
  return description;
}

[[noreturn]] void fail(const std::string& what) {
  const std::string detail = innermost_hdf5_error();
  H5Eclear2(H5E_DEFAULT);
  throw std::runtime_error(detail.empty() ? what : what + " (" + detail + ")");
}

void check(herr_t status, const std::string& what) {
  if (status < 0) fail(what);
}

// ---------------------------------------------------------------------------
// Identifiers
// ---------------------------------------------------------------------------

// Owner of one HDF5 identifier, released with the close function matching its kind.
class Handle {
 public:
  using CloseFunction = herr_t (*)(hid_t);

  Handle(hid_t id, CloseFunction close_function, const std::string& what)
      : id_(id), close_function_(close_function) {
    if (id_ < 0) fail(what);
  }
  Handle(Handle&& other) noexcept
      : id_(std::exchange(other.id_, H5I_INVALID_HID)), close_function_(other.close_function_) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle& operator=(Handle&&) = delete;
  ~Handle() {
    if (id_ >= 0) close_function_(id_);
  }

  hid_t get() const { return id_; }

  // Closes now and reports failure (closing a file is where buffered data is written).
  void close(const std::string& what) {
    const herr_t status = close_function_(std::exchange(id_, H5I_INVALID_HID));
    check(status, what);
  }

 private:
  hid_t id_;
  CloseFunction close_function_;
};

Handle scalar_space() { return {H5Screate(H5S_SCALAR), H5Sclose, "creating a scalar dataspace"}; }

Handle vector_space(std::size_t size) {
  const hsize_t dimensions[1] = {static_cast<hsize_t>(size)};
  return {H5Screate_simple(1, dimensions, nullptr), H5Sclose, "creating a dataspace"};
}

// Variable-length, null-terminated UTF-8 strings: what the writer uses in the file and memory.
Handle variable_string_type() {
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose, "copying the string type");
  check(H5Tset_size(type.get(), H5T_VARIABLE), "making the string type variable-length");
  check(H5Tset_cset(type.get(), H5T_CSET_UTF8), "setting the string type to UTF-8");
  return type;
}

// Groups that remember the order their members were created in, so channels read back in order.
Handle create_ordered_group(hid_t parent, const std::string& name) {
  Handle properties(H5Pcreate(H5P_GROUP_CREATE), H5Pclose, "creating group properties");
  check(H5Pset_link_creation_order(properties.get(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED),
        "tracking creation order");
  return {H5Gcreate2(parent, name.c_str(), H5P_DEFAULT, properties.get(), H5P_DEFAULT), H5Gclose,
          "creating group /" + name};
}

Handle open_group(hid_t parent, const std::string& name) {
  return {H5Gopen2(parent, name.c_str(), H5P_DEFAULT), H5Gclose, "opening group /" + name};
}

bool has_link(hid_t parent, const std::string& name) {
  const htri_t exists = H5Lexists(parent, name.c_str(), H5P_DEFAULT);
  if (exists < 0) fail("looking for " + name);
  return exists > 0;
}

// A member name must be one HDF5 link name: not empty, no '/', not ".".
void check_member_name(const std::string& name, const std::string& kind) {
  if (name.empty() || name == "." || name.find('/') != std::string::npos)
    throw std::runtime_error(kind + " name \"" + name + "\" is not usable as an HDF5 name (empty, \".\" or has '/')");
}

// ---------------------------------------------------------------------------
// Writing attributes and datasets
// ---------------------------------------------------------------------------

void write_string_attribute(hid_t object, const std::string& name, const std::string& value) {
  const Handle type = variable_string_type();
  const Handle space = scalar_space();
  const Handle attribute(H5Acreate2(object, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
                         H5Aclose, "creating attribute " + name);
  const char* text = value.c_str();
  check(H5Awrite(attribute.get(), type.get(), &text), "writing attribute " + name);
}

void write_double_attribute(hid_t object, const std::string& name, double value) {
  const Handle space = scalar_space();
  const Handle attribute(H5Acreate2(object, name.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT),
                         H5Aclose, "creating attribute " + name);
  check(H5Awrite(attribute.get(), H5T_NATIVE_DOUBLE, &value), "writing attribute " + name);
}

void write_integer_attribute(hid_t object, const std::string& name, std::int64_t value) {
  const Handle space = scalar_space();
  const Handle attribute(H5Acreate2(object, name.c_str(), H5T_STD_I64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT),
                         H5Aclose, "creating attribute " + name);
  check(H5Awrite(attribute.get(), H5T_NATIVE_INT64, &value), "writing attribute " + name);
}

Handle write_vector_dataset(hid_t parent, const std::string& name, const std::vector<double>& values) {
  const Handle space = vector_space(values.size());
  Handle dataset(H5Dcreate2(parent, name.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT,
                            H5P_DEFAULT),
                 H5Dclose, "creating dataset " + name);
  if (!values.empty())
    check(H5Dwrite(dataset.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()),
          "writing dataset " + name);
  return dataset;
}

Handle write_scalar_dataset(hid_t parent, const std::string& name, double value) {
  const Handle space = scalar_space();
  Handle dataset(H5Dcreate2(parent, name.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT,
                            H5P_DEFAULT),
                 H5Dclose, "creating dataset " + name);
  check(H5Dwrite(dataset.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, &value),
        "writing dataset " + name);
  return dataset;
}

// A rows x columns table of doubles, row-major.
void write_table_dataset(hid_t parent, const std::string& name, std::size_t rows, std::size_t columns,
                         const std::vector<double>& values, const std::string& unit) {
  const hsize_t dimensions[2] = {static_cast<hsize_t>(rows), static_cast<hsize_t>(columns)};
  const Handle space(H5Screate_simple(2, dimensions, nullptr), H5Sclose, "creating a dataspace");
  const Handle dataset(H5Dcreate2(parent, name.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT,
                                  H5P_DEFAULT),
                       H5Dclose, "creating dataset " + name);
  if (!values.empty())
    check(H5Dwrite(dataset.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()),
          "writing dataset " + name);
  write_string_attribute(dataset.get(), "unit", unit);
}

void write_string_dataset(hid_t parent, const std::string& name, const std::vector<std::string>& values);

// /kinematics: the frames of Results::kinematics as tables a viewer can read: per frame the
// segments' CG positions (frames x 3 segments) and attitudes (frames x 9 segments, rows = segment
// axes), per belt its vertices (frames x 3 vertices, NaN past the vertices in play); the
// ellipsoids (segment, semi-axes, centre, orientation; segment -1 fixed in the vehicle, e.g. an
// air bag's panel) and the planes' corners; per air bag its centre, axes and semi-axes per frame.
void write_kinematics(hid_t root, const Kinematics& kinematics) {
  if (kinematics.frames.empty()) return;
  const Handle group = create_ordered_group(root, "kinematics");
  const std::size_t frames = kinematics.frames.size(), segments = kinematics.segments.size();
  std::vector<double> time, positions, attitudes;
  for (const KinematicFrame& frame : kinematics.frames) {
    time.push_back(frame.time);
    for (const auto& p : frame.positions) positions.insert(positions.end(), p.begin(), p.end());
    for (const auto& a : frame.attitudes) attitudes.insert(attitudes.end(), a.begin(), a.end());
  }
  write_table_dataset(group.get(), "time", frames, 1, time, "s");
  write_string_dataset(group.get(), "segments", kinematics.segments);
  write_table_dataset(group.get(), "segment_positions", frames, 3 * segments, positions, "m");
  write_table_dataset(group.get(), "segment_attitudes", frames, 9 * segments, attitudes, "1");
  std::vector<double> ellipsoids;
  for (const KinematicEllipsoid& e : kinematics.ellipsoids) {
    ellipsoids.push_back(e.segment);
    ellipsoids.insert(ellipsoids.end(), e.semi_axes.begin(), e.semi_axes.end());
    ellipsoids.insert(ellipsoids.end(), e.center.begin(), e.center.end());
    ellipsoids.insert(ellipsoids.end(), e.orientation.begin(), e.orientation.end());
  }
  write_table_dataset(group.get(), "ellipsoids", kinematics.ellipsoids.size(), 16, ellipsoids, "m");
  write_string_dataset(group.get(), "planes", kinematics.planes);
  std::vector<double> corners;
  for (const auto& c : kinematics.plane_corners) corners.insert(corners.end(), c.begin(), c.end());
  write_table_dataset(group.get(), "plane_corners", kinematics.planes.size(), 9, corners, "m");
  write_string_dataset(group.get(), "belts", kinematics.belts);
  for (std::size_t b = 0; b < kinematics.belts.size(); ++b) {
    std::size_t most = 0;
    for (const KinematicFrame& frame : kinematics.frames) most = std::max(most, frame.belts[b].size());
    std::vector<double> vertices(frames * 3 * most, std::numeric_limits<double>::quiet_NaN());
    for (std::size_t f = 0; f < frames; ++f)
      for (std::size_t v = 0; v < kinematics.frames[f].belts[b].size(); ++v)
        for (int k = 0; k < 3; ++k) vertices[f * 3 * most + 3 * v + k] = kinematics.frames[f].belts[b][v][k];
    check_member_name(kinematics.belts[b], "belt");
    write_table_dataset(group.get(), "belt_" + kinematics.belts[b], frames, 3 * most, vertices, "m");
  }
  // Per bag and frame: its centre, axes (rows) and semi-axes now.
  write_string_dataset(group.get(), "airbags", kinematics.airbags);
  for (std::size_t b = 0; b < kinematics.airbags.size(); ++b) {
    std::vector<double> poses;
    for (const KinematicFrame& frame : kinematics.frames) {
      const KinematicEllipsoid& bag = frame.airbags[b];
      poses.insert(poses.end(), bag.center.begin(), bag.center.end());
      poses.insert(poses.end(), bag.orientation.begin(), bag.orientation.end());
      poses.insert(poses.end(), bag.semi_axes.begin(), bag.semi_axes.end());
    }
    check_member_name(kinematics.airbags[b], "air bag");
    write_table_dataset(group.get(), "airbag_" + kinematics.airbags[b], frames, 15, poses, "m");
  }
}

void write_string_dataset(hid_t parent, const std::string& name, const std::vector<std::string>& values) {
  const Handle type = variable_string_type();
  const Handle space = vector_space(values.size());
  const Handle dataset(H5Dcreate2(parent, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT,
                                  H5P_DEFAULT),
                       H5Dclose, "creating dataset " + name);
  std::vector<const char*> texts;
  texts.reserve(values.size());
  for (const auto& value : values) texts.push_back(value.c_str());
  if (!texts.empty())
    check(H5Dwrite(dataset.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, texts.data()),
          "writing dataset " + name);
}

// ---------------------------------------------------------------------------
// Reading attributes and datasets
// ---------------------------------------------------------------------------

// Reads a scalar string attribute, variable-length or fixed-length.
std::string read_string_attribute(hid_t object, const std::string& name) {
  const Handle attribute(H5Aopen(object, name.c_str(), H5P_DEFAULT), H5Aclose, "opening attribute " + name);
  const Handle file_type(H5Aget_type(attribute.get()), H5Tclose, "reading the type of attribute " + name);
  if (H5Tget_class(file_type.get()) != H5T_STRING)
    throw std::runtime_error("attribute " + name + " is not a string");
  const Handle space(H5Aget_space(attribute.get()), H5Sclose, "reading the dataspace of attribute " + name);
  if (H5Sget_simple_extent_npoints(space.get()) != 1)
    throw std::runtime_error("attribute " + name + " is not a single string");

  if (H5Tis_variable_str(file_type.get()) > 0) {
    const Handle memory_type = variable_string_type();
    char* text = nullptr;
    check(H5Aread(attribute.get(), memory_type.get(), &text), "reading attribute " + name);
    std::string value = text != nullptr ? text : "";
    H5free_memory(text);
    return value;
  }

  const std::size_t size = H5Tget_size(file_type.get());
  const Handle memory_type(H5Tcopy(file_type.get()), H5Tclose, "copying the type of attribute " + name);
  std::string buffer(size, '\0');
  check(H5Aread(attribute.get(), memory_type.get(), buffer.data()), "reading attribute " + name);
  buffer.resize(buffer.find('\0') == std::string::npos ? size : buffer.find('\0'));
  if (H5Tget_strpad(file_type.get()) == H5T_STR_SPACEPAD)
    buffer.erase(buffer.find_last_not_of(' ') + 1);
  return buffer;
}

// Reads a scalar numeric attribute converted to `memory_type`.
template <typename Value>
Value read_numeric_attribute(hid_t object, const std::string& name, hid_t memory_type) {
  const Handle attribute(H5Aopen(object, name.c_str(), H5P_DEFAULT), H5Aclose, "opening attribute " + name);
  const Handle file_type(H5Aget_type(attribute.get()), H5Tclose, "reading the type of attribute " + name);
  const H5T_class_t type_class = H5Tget_class(file_type.get());
  if (type_class != H5T_FLOAT && type_class != H5T_INTEGER)
    throw std::runtime_error("attribute " + name + " is not a number");
  const Handle space(H5Aget_space(attribute.get()), H5Sclose, "reading the dataspace of attribute " + name);
  if (H5Sget_simple_extent_npoints(space.get()) != 1)
    throw std::runtime_error("attribute " + name + " is not a single number");
  Value value{};
  check(H5Aread(attribute.get(), memory_type, &value), "reading attribute " + name);
  return value;
}

double read_double_attribute(hid_t object, const std::string& name) {
  return read_numeric_attribute<double>(object, name, H5T_NATIVE_DOUBLE);
}

std::int64_t read_integer_attribute(hid_t object, const std::string& name) {
  return read_numeric_attribute<std::int64_t>(object, name, H5T_NATIVE_INT64);
}

// Number of elements of a dataset that must be one-dimensional (or scalar when allowed).
std::size_t dataset_length(hid_t dataset, const std::string& name, bool scalar_expected) {
  const Handle space(H5Dget_space(dataset), H5Sclose, "reading the dataspace of " + name);
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank < 0) fail("reading the rank of " + name);
  if (scalar_expected ? rank != 0 : rank != 1)
    throw std::runtime_error(name + " must be " + (scalar_expected ? "a scalar" : "one-dimensional"));
  const hssize_t points = H5Sget_simple_extent_npoints(space.get());
  if (points < 0) fail("reading the size of " + name);
  return static_cast<std::size_t>(points);
}

Handle open_dataset(hid_t parent, const std::string& name) {
  return {H5Dopen2(parent, name.c_str(), H5P_DEFAULT), H5Dclose, "opening dataset " + name};
}

std::vector<double> read_vector_dataset(hid_t dataset, const std::string& name) {
  std::vector<double> values(dataset_length(dataset, name, false));
  if (!values.empty())
    check(H5Dread(dataset, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()),
          "reading dataset " + name);
  return values;
}

double read_scalar_dataset(hid_t dataset, const std::string& name) {
  dataset_length(dataset, name, true);
  double value = 0.0;
  check(H5Dread(dataset, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, &value), "reading dataset " + name);
  return value;
}

// Reads a one-dimensional string dataset, variable-length or fixed-length.
std::vector<std::string> read_string_dataset(hid_t parent, const std::string& name) {
  const Handle dataset = open_dataset(parent, name);
  const Handle file_type(H5Dget_type(dataset.get()), H5Tclose, "reading the type of " + name);
  if (H5Tget_class(file_type.get()) != H5T_STRING) throw std::runtime_error(name + " is not a string dataset");
  const std::size_t count = dataset_length(dataset.get(), name, false);
  std::vector<std::string> values;
  if (count == 0) return values;
  values.reserve(count);

  if (H5Tis_variable_str(file_type.get()) > 0) {
    const Handle memory_type = variable_string_type();
    const Handle space(H5Dget_space(dataset.get()), H5Sclose, "reading the dataspace of " + name);
    std::vector<char*> texts(count, nullptr);
    check(H5Dread(dataset.get(), memory_type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, texts.data()),
          "reading dataset " + name);
    for (const char* text : texts) values.emplace_back(text != nullptr ? text : "");
    H5Dvlen_reclaim(memory_type.get(), space.get(), H5P_DEFAULT, texts.data());
    return values;
  }

  const std::size_t size = H5Tget_size(file_type.get());
  const Handle memory_type(H5Tcopy(file_type.get()), H5Tclose, "copying the type of " + name);
  std::string buffer(size * count, '\0');
  check(H5Dread(dataset.get(), memory_type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, buffer.data()),
        "reading dataset " + name);
  const bool space_padded = H5Tget_strpad(file_type.get()) == H5T_STR_SPACEPAD;
  for (std::size_t index = 0; index < count; ++index) {
    std::string value = buffer.substr(index * size, size);
    value.resize(value.find('\0') == std::string::npos ? size : value.find('\0'));
    if (space_padded) value.erase(value.find_last_not_of(' ') + 1);
    values.push_back(std::move(value));
  }
  return values;
}

// Member names of a group, in creation order when the group tracks it, else by name.
std::vector<std::string> member_names(hid_t group, const std::string& group_name) {
  const Handle properties(H5Gget_create_plist(group), H5Pclose, "reading the properties of " + group_name);
  unsigned order_flags = 0;
  check(H5Pget_link_creation_order(properties.get(), &order_flags), "reading the link order of " + group_name);
  const H5_index_t index = (order_flags & H5P_CRT_ORDER_INDEXED) ? H5_INDEX_CRT_ORDER : H5_INDEX_NAME;

  H5G_info_t info;
  check(H5Gget_info(group, &info), "reading " + group_name);
  std::vector<std::string> names;
  names.reserve(info.nlinks);
  for (hsize_t position = 0; position < info.nlinks; ++position) {
    const ssize_t length = H5Lget_name_by_idx(group, ".", index, H5_ITER_INC, position, nullptr, 0, H5P_DEFAULT);
    if (length < 0) fail("listing " + group_name);
    std::string name(static_cast<std::size_t>(length) + 1, '\0');
    if (H5Lget_name_by_idx(group, ".", index, H5_ITER_INC, position, name.data(), name.size(), H5P_DEFAULT) < 0)
      fail("listing " + group_name);
    name.resize(static_cast<std::size_t>(length));
    names.push_back(std::move(name));
  }
  return names;
}

// ---------------------------------------------------------------------------
// The layout
// ---------------------------------------------------------------------------

void write_layout(const Results& results, const ResultsMetadata& metadata, const std::filesystem::path& file) {
  Handle root(H5Fcreate(file.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose, "creating the file");

  write_string_attribute(root.get(), "case", metadata.case_name.empty() ? results.case_name : metadata.case_name);
  write_string_attribute(root.get(), "case_sha256", metadata.case_sha256);
  write_string_attribute(root.get(), "code_version",
                         metadata.code_version.empty() ? std::string(code_version()) : metadata.code_version);
  write_string_attribute(root.get(), "created_utc",
                         metadata.created_utc.empty() ? utc_timestamp_now() : metadata.created_utc);
  write_string_attribute(root.get(), "units_system", units_system_text);

  {
    const Handle time = write_vector_dataset(root.get(), "time", results.time);
    write_string_attribute(time.get(), "unit", "s");
  }

  {
    const Handle channels = create_ordered_group(root.get(), "channels");
    for (const Channel& channel : results.channels) {
      check_member_name(channel.name, "channel");
      if (channel.values.size() != results.time.size())
        throw std::runtime_error("channel " + channel.name + " has " + std::to_string(channel.values.size()) +
                                 " values for " + std::to_string(results.time.size()) + " time samples");
      if (has_link(channels.get(), channel.name))
        throw std::runtime_error("channel " + channel.name + " appears twice");
      const Handle dataset = write_vector_dataset(channels.get(), channel.name, channel.values);
      write_string_attribute(dataset.get(), "unit", channel.unit);
      write_string_attribute(dataset.get(), "description", channel.description);
      write_string_attribute(dataset.get(), "source", channel.source);
    }
  }

  {
    const Handle scalars = create_ordered_group(root.get(), "scalars");
    for (const Scalar& scalar : results.scalars) {
      check_member_name(scalar.name, "scalar");
      if (has_link(scalars.get(), scalar.name)) throw std::runtime_error("scalar " + scalar.name + " appears twice");
      const Handle dataset = write_scalar_dataset(scalars.get(), scalar.name, scalar.value);
      write_string_attribute(dataset.get(), "unit", scalar.unit);
      write_string_attribute(dataset.get(), "description", scalar.description);
    }
  }

  {
    const Handle solver = create_ordered_group(root.get(), "solver");
    const SolverStatistics& statistics = results.solver;
    write_string_attribute(solver.get(), "method", statistics.method);
    write_double_attribute(solver.get(), "rtol", statistics.relative_tolerance);
    write_double_attribute(solver.get(), "atol", statistics.absolute_tolerance);
    write_double_attribute(solver.get(), "wall_s", statistics.wall_seconds);
    write_integer_attribute(solver.get(), "steps", statistics.steps);
    write_integer_attribute(solver.get(), "rhs_evals", statistics.rhs_evaluations);
    write_integer_attribute(solver.get(), "events", statistics.events);
    write_integer_attribute(solver.get(), "reinitializations", statistics.reinitializations);
    if (!statistics.stopped_early.empty()) write_string_attribute(solver.get(), "stopped_early", statistics.stopped_early);
  }

  write_string_dataset(root.get(), "messages", results.messages);
  write_kinematics(root.get(), results.kinematics);
  root.close("closing the file");
}

// Calls visit(name, dataset) for every dataset of the group `group_name` of `parent`, in member order.
template <class Visit>
void for_each_dataset(hid_t parent, const std::string& group_name, Visit visit) {
  const Handle group = open_group(parent, group_name);
  for (const std::string& name : member_names(group.get(), "/" + group_name)) {
    const Handle dataset = open_dataset(group.get(), name);
    visit(name, dataset.get());
  }
}

Results read_layout(const std::filesystem::path& file, ResultsMetadata* metadata) {
  const Handle root(H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, "opening the file");
  Results results;

  results.case_name = read_string_attribute(root.get(), "case");
  if (metadata != nullptr) {
    metadata->case_name = results.case_name;
    metadata->case_sha256 = read_string_attribute(root.get(), "case_sha256");
    metadata->code_version = read_string_attribute(root.get(), "code_version");
    metadata->created_utc = read_string_attribute(root.get(), "created_utc");
  }

  {
    const Handle time = open_dataset(root.get(), "time");
    results.time = read_vector_dataset(time.get(), "time");
  }

  for_each_dataset(root.get(), "channels", [&](const std::string& name, hid_t dataset) {
    Channel channel;
    channel.name = name;
    channel.values = read_vector_dataset(dataset, name);
    if (channel.values.size() != results.time.size())
      throw std::runtime_error("channel " + name + " has " + std::to_string(channel.values.size()) + " values for " +
                               std::to_string(results.time.size()) + " time samples");
    channel.unit = read_string_attribute(dataset, "unit");
    channel.description = read_string_attribute(dataset, "description");
    channel.source = read_string_attribute(dataset, "source");
    results.channels.push_back(std::move(channel));
  });
  for_each_dataset(root.get(), "scalars", [&](const std::string& name, hid_t dataset) {
    Scalar scalar;
    scalar.name = name;
    scalar.value = read_scalar_dataset(dataset, name);
    scalar.unit = read_string_attribute(dataset, "unit");
    scalar.description = read_string_attribute(dataset, "description");
    results.scalars.push_back(std::move(scalar));
  });

  {
    const Handle solver = open_group(root.get(), "solver");
    SolverStatistics& statistics = results.solver;
    statistics.method = read_string_attribute(solver.get(), "method");
    statistics.relative_tolerance = read_double_attribute(solver.get(), "rtol");
    statistics.absolute_tolerance = read_double_attribute(solver.get(), "atol");
    statistics.wall_seconds = read_double_attribute(solver.get(), "wall_s");
    statistics.steps = static_cast<long>(read_integer_attribute(solver.get(), "steps"));
    statistics.rhs_evaluations = static_cast<long>(read_integer_attribute(solver.get(), "rhs_evals"));
    statistics.events = static_cast<long>(read_integer_attribute(solver.get(), "events"));
    statistics.reinitializations = static_cast<long>(read_integer_attribute(solver.get(), "reinitializations"));
    if (H5Aexists(solver.get(), "stopped_early") > 0)
      statistics.stopped_early = read_string_attribute(solver.get(), "stopped_early");
  }

  if (has_link(root.get(), "messages")) results.messages = read_string_dataset(root.get(), "messages");
  return results;
}


} // namespace

void write_results_file(const Results& results, const ResultsMetadata& metadata, const std::filesystem::path& file) {
  try {
    if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
    replace_file_atomically(file, [&](const std::filesystem::path& temporary) {
      const QuietHdf5Errors quiet;
      write_layout(results, metadata, temporary);
    });
  } catch (const std::exception& error) {
    throw std::runtime_error("cannot write results file " + file.string() + ": " + error.what());
  }
}

Results read_results_file(const std::filesystem::path& file, ResultsMetadata* metadata) {
  try {
    const QuietHdf5Errors quiet;
    return read_layout(file, metadata);
  } catch (const std::exception& error) {
    throw std::runtime_error("cannot read results file " + file.string() + ": " + error.what());
  }
}

std::string utc_timestamp_now() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[sizeof "YYYY-MM-DDTHH:MM:SSZ"];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

} // namespace cvs
