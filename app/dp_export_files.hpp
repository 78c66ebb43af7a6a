// The --export-dp files of one solving command (docs/export.md): one per
// solve whose result the command keeps (solve: FILE; study: FILE_<strategy>
// per strategy; sweep: FILE_point<i> per point), each named and described
// for the p2 problem. Checked before solving (folder, free space, file-size
// limit, memory), written to a temporary name beside FILE as each solve
// ends, and renamed to their names together once the command has succeeded:
// every file complete, or none.
#pragma once

#include <string>
#include <vector>

#include "export/dp_export_writer.hpp"
#include "app/p2_setup.hpp"
#include "app/run_listener.hpp"

namespace hevdp::app {

class DpExportFiles {
 public:
  // Disabled (sink() gives none) when no export file is asked for; else
  // throws InputError about {export_dp} when `files` files of this setup's
  // size cannot be written. Made before the P2Solver, so that nothing is
  // built for a run that would be refused. The root's listener hears each
  // file's size and writing time.
  DpExportFiles(const P2Request& request, const Setup& setup, int files, RunListener& listener,
                const ProcessGroup& group);
  // The same for a problem of another model, from its shape and its solve's memory estimate.
  DpExportFiles(const std::optional<std::string>& export_dp, const std::optional<double>& memory_limit_mib,
                const dp::ProblemShape& shape, const dp::MemoryEstimate& solve, int files, RunListener& listener,
                const ProcessGroup& group);
  DpExportFiles(const DpExportFiles&) = delete;
  DpExportFiles& operator=(const DpExportFiles&) = delete;
  ~DpExportFiles();  // removes the temporary files of a command that did not finish

  // What a solve's P2Solver::solve writes its export with; `suffix` names
  // the solve among the command's ("" for a lone solve).
  SolutionSink sink(const std::string& suffix);
  // Writes one solve's file under a temporary name (the sinks' work, for any model).
  void write(const std::string& suffix, const dp::Problem& problem, const dp::Solution& solution,
             const hdf5_export::DpExportLabels& labels, const hdf5_export::DpExportAttributes& attributes);
  bool enabled() const { return !path_.empty(); }
  // Renames every file written to its name.
  void commit();

  // FILE with _suffix before its extension: out/x.h5 + "a" -> out/x_a.h5.
  static std::string file_name(const std::string& path, const std::string& suffix);

 private:
  const P2Request* request_ = nullptr;  // the p2 request and setup its sinks describe
  const Setup* setup_ = nullptr;
  std::string path_;
  RunListener* listener_ = nullptr;  // null on ranks other than the root
  std::vector<std::pair<std::string, std::string>> written_;  // temporary name, final name
};

}  // namespace hevdp::app
