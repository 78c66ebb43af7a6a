#include "export/dp_export_writer.hpp"

#include <H5Cpp.h>
#include <fmt/format.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "export/dp_export_layout.hpp"

namespace hevdp::hdf5_export {
namespace {

using Shape = std::vector<hsize_t>;

Shape to_hsize(const std::vector<unsigned long long>& v) { return Shape(v.begin(), v.end()); }

H5::StrType text_type() {
  H5::StrType t(H5::PredType::C_S1, H5T_VARIABLE);
  t.setCset(H5T_CSET_UTF8);  // h5py reads it as str, MATLAB as char
  return t;
}

void set_attribute(H5::H5Object& object, const std::string& name, const DpExportValue& value) {
  const H5::DataSpace scalar(H5S_SCALAR);
  if (const auto* text = std::get_if<std::string>(&value)) {
    const H5::StrType t = text_type();
    object.createAttribute(name, t, scalar).write(t, *text);
  } else if (const auto* real = std::get_if<double>(&value)) {
    object.createAttribute(name, H5::PredType::IEEE_F64LE, scalar).write(H5::PredType::NATIVE_DOUBLE, real);
  } else {
    object.createAttribute(name, H5::PredType::STD_I64LE, scalar)
        .write(H5::PredType::NATIVE_LLONG, &std::get<long long>(value));
  }
}

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ",") + n;
  return s;
}

// A chunked, shuffled and gzip-compressed dataset written from `data` in one
// call: HDF5 gathers and compresses one chunk at a time.
H5::DataSet write_array(H5::H5File& file, const std::string& name, const Shape& shape, const H5::PredType& file_type,
                        const H5::PredType& memory_type, std::size_t element_bytes, const void* data) {
  const H5::DataSpace space(static_cast<int>(shape.size()), shape.data());
  H5::DSetCreatPropList create;
  std::vector<unsigned long long> dims(shape.begin(), shape.end());
  const Shape chunk = to_hsize(dp_export::chunk_shape(dims, element_bytes));
  create.setChunk(static_cast<int>(chunk.size()), chunk.data());
  create.setShuffle();
  create.setDeflate(dp_export::kDeflateLevel);
  H5::DataSet set = file.createDataSet(name, file_type, space, create);
  set.write(data, memory_type);
  return set;
}

const H5::PredType& policy_type(int bytes) {
  // PolicyStore keeps each index little-endian in `bytes` bytes.
  if (bytes == 1) return H5::PredType::STD_U8LE;
  if (bytes == 2) return H5::PredType::STD_U16LE;
  return H5::PredType::STD_U32LE;
}

void write_vector(H5::Group& group, const std::string& name, const std::vector<double>& values) {
  const hsize_t n = values.size();
  const H5::DataSpace space(1, &n);
  group.createDataSet(name, H5::PredType::IEEE_F64LE, space).write(values.data(), H5::PredType::NATIVE_DOUBLE);
}

void write_contents(H5::H5File& file, const dp::Problem& problem, const dp::Solution& solution,
                    const DpExportLabels& labels, const DpExportAttributes& attributes) {
  std::vector<std::string> state_names{"stage"}, control_names;
  for (const dp::StateDim& d : problem.states.dims()) state_names.push_back(d.name);
  for (const dp::ControlDim& d : problem.controls.dims()) control_names.push_back(d.name);
  const std::string dims = joined(state_names);

  set_attribute(file, "format", std::string(dp_export::kFormat));
  set_attribute(file, "format_version", static_cast<long long>(dp_export::kFormatVersion));
  set_attribute(file, "n_stages", static_cast<long long>(problem.n_stages));
  set_attribute(file, "state_dims", joined({state_names.begin() + 1, state_names.end()}));
  set_attribute(file, "control_dims", joined(control_names));
  set_attribute(file, "stage_inputs", joined(labels.stage_inputs));
  for (const auto& [name, value] : attributes) set_attribute(file, name, value);

  H5::Group states = file.createGroup(dp_export::kStates);
  const dp_state_grid grid = problem.states.to_shared();  // node values as the engine computes them
  for (int dim = 0; dim < problem.states.n_dims(); ++dim) {
    const dp::StateDim& d = problem.states.dims()[dim];
    std::vector<double> values(static_cast<std::size_t>(d.size));
    for (int i = 0; i < d.size; ++i) values[i] = dp_state_value(&grid, dim, i);
    write_vector(states, d.name, values);
    H5::DataSet set = states.openDataSet(d.name);
    set_attribute(set, "kind", std::string(d.kind == DP_CONTINUOUS ? "continuous" : "discrete"));
    set_attribute(set, "memory", static_cast<long long>(d.memory));
    if (d.kind == DP_CONTINUOUS) {
      set_attribute(set, "lo", d.lo);
      set_attribute(set, "step", d.step);
      set_attribute(set, "edge_weight", d.edge_weight);
    }
  }
  H5::Group controls = file.createGroup(dp_export::kControls);
  for (const dp::ControlDim& d : problem.controls.dims()) write_vector(controls, d.name, d.values);

  if (labels.stage_inputs.size() != static_cast<std::size_t>(problem.n_exo))
    throw std::logic_error("dp export: one label per exogenous input expected");
  H5::Group inputs = file.createGroup(dp_export::kStageInputs);
  for (int e = 0; e < problem.n_exo; ++e) {
    std::vector<double> column(static_cast<std::size_t>(problem.n_stages));
    for (int k = 0; k < problem.n_stages; ++k) column[k] = problem.exo_at(k)[e];
    write_vector(inputs, labels.stage_inputs[e], column);
  }

  const Shape values_shape = to_hsize(dp_export::array_shape(problem.states, problem.n_stages + 1));
  H5::DataSet cost = write_array(file, dp_export::kCostToGo, values_shape, H5::PredType::IEEE_F64LE,
                                 H5::PredType::NATIVE_DOUBLE, sizeof(dp_real), solution.cost_to_go.data());
  set_attribute(cost, "dims", dims);
  set_attribute(cost, "unit", labels.cost_unit);
  H5::DataSet violation = write_array(file, dp_export::kViolation, values_shape, H5::PredType::IEEE_F64LE,
                                      H5::PredType::NATIVE_DOUBLE, sizeof(dp_real), solution.violation.data());
  set_attribute(violation, "dims", dims);
  set_attribute(violation, "unit", labels.violation_unit);

  const int width = solution.policy.bytes_per_entry();
  const Shape policy_shape = to_hsize(dp_export::array_shape(problem.states, problem.n_stages));
  H5::DataSet policy = write_array(file, dp_export::kPolicy, policy_shape, policy_type(width), policy_type(width),
                                   static_cast<std::size_t>(width), solution.policy.bytes().data());
  set_attribute(policy, "dims", dims);
  set_attribute(policy, "n_controls", static_cast<long long>(problem.controls.n_controls()));
  set_attribute(policy, "control_dims", joined(control_names));

  for (const auto& [path, text] : labels.descriptions) {
    H5::DataSet set = file.openDataSet(path);
    set_attribute(set, "description", text);
  }
}

// Writes the file; throws std::runtime_error when it fails. Only for the
// child process of write_dp_export, which ends with _exit: after a failure
// the file object is left alone, as closing it again would print or crash.
void write_file(const std::string& path, const dp::Problem& problem, const dp::Solution& solution,
                const DpExportLabels& labels, const DpExportAttributes& attributes) {
  H5::Exception::dontPrint();  // the message goes into the exception, not a stack dump on stderr
  try {
    auto* file = new H5::H5File(path, H5F_ACC_TRUNC);
    write_contents(*file, problem, solution, labels, attributes);
    file->close();  // flushes: a full disk may show only here
    delete file;
  } catch (const H5::Exception& e) {
    throw std::runtime_error(fmt::format("{} ({})", e.getDetailMsg(), e.getFuncName()));
  }
}

}  // namespace

void write_dp_export(const std::string& path, const dp::Problem& problem, const dp::Solution& solution,
                     const DpExportLabels& labels, const DpExportAttributes& attributes) {
  // Every stage's rows: a checkpointed solution has them only at its checkpoints
  // (SolveSettings::full_store keeps them all for an export).
  if (!solution.full_store()) throw std::logic_error("an export needs the full store of the solution's value rows");
  // HDF5 1.10 does not survive a failed write (a full disk): its close then
  // fails and leaves the file in its table of open objects, and the next
  // close, or the library's own at exit, crashes. So a child process writes
  // the file and reports back; it reads the solution's pages shared with
  // this process (copy-on-write, never written), so they are not copied.
  int pipe_fds[2];
  if (::pipe(pipe_fds) != 0) throw std::runtime_error(fmt::format("cannot write '{}': pipe: {}", path, std::strerror(errno)));
  const pid_t child = ::fork();
  if (child < 0) {
    const int error = errno;
    ::close(pipe_fds[0]);
    ::close(pipe_fds[1]);
    throw std::runtime_error(fmt::format("cannot write '{}': fork: {}", path, std::strerror(error)));
  }
  if (child == 0) {
    ::close(pipe_fds[0]);
    std::string failure;
    try {
      write_file(path, problem, solution, labels, attributes);
    } catch (const std::exception& e) {
      failure = e.what();
    }
    if (!failure.empty()) {
      const ssize_t written = ::write(pipe_fds[1], failure.data(), failure.size());
      (void)written;
    }
    ::_exit(failure.empty() ? 0 : 1);  // no exit handlers: they belong to the parent (MPI, HDF5's, tests')
  }
  ::close(pipe_fds[1]);
  std::string message;
  char buffer[512];
  for (ssize_t n; (n = ::read(pipe_fds[0], buffer, sizeof buffer)) != 0;) {
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) break;
    message.append(buffer, static_cast<std::size_t>(n));
  }
  ::close(pipe_fds[0]);
  int status = 0;
  while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return;
  if (message.empty())
    message = WIFSIGNALED(status) ? fmt::format("the writing process ended on signal {}", WTERMSIG(status))
                                  : "the writing process failed";
  throw std::runtime_error(fmt::format("cannot write '{}': {}", path, message));
}

bool dp_export_built() { return true; }

}  // namespace hevdp::hdf5_export
