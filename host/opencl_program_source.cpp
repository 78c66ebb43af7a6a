#include "host/opencl_program_source.hpp"

#include <fmt/format.h>

#include <sstream>
#include <stdexcept>
#include <vector>

const char* hevdp_embedded_dp_common_h();
const char* hevdp_embedded_dp_lanes_h();
const char* hevdp_embedded_dp_vector_lanes_h();
const char* hevdp_embedded_prepared_controls_cl();
const char* hevdp_embedded_reference_stage_cl();
const char* hevdp_embedded_structure_aware_stage_cl();
const char* hevdp_embedded_line_stage_cl();
const char* hevdp_embedded_plane_stage_cl();
const char* hevdp_embedded_uniform_violation_cl();

namespace hevdp::dp {
namespace {

// Replaces each line `#include "NAME"` whose NAME is one of `files` by that
// file's text, recursively; other lines (system headers inside the C++-only
// branches) stay as they are. Include guards and #if work as in C++.
void expand(const std::string& text, const std::vector<KernelSource>& files, int depth, std::string& out) {
  if (depth > 16) throw std::logic_error("kernel sources include each other too deeply");
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    const std::string::size_type open = line.find("#include \"");
    const KernelSource* file = nullptr;
    if (open != std::string::npos && line.find_first_not_of(" \t") == open) {
      const std::string::size_type begin = open + 10;
      const std::string name = line.substr(begin, line.find('"', begin) - begin);
      for (const KernelSource& f : files)
        if (f.name == name) file = &f;
    }
    if (file) {
      expand(file->text, files, depth + 1, out);
    } else {
      out += line;
      out += '\n';
    }
  }
}

}  // namespace

std::string opencl_program_source(const Model& model, int n_groups, int lanes) {
  const KernelSource model_source = model.kernel_source();
  // A model's per-lane header, of its line or its plane form.
  const KernelSource model_lanes = model.has_line_form() ? model.line_lanes_source() : model.plane_lanes_source();
  std::vector<KernelSource> files = {{"dp_common.h", hevdp_embedded_dp_common_h()},
                                     {"dp_lanes.h", hevdp_embedded_dp_lanes_h()},
                                     {"dp_vector_lanes.h", hevdp_embedded_dp_vector_lanes_h()},
                                     {"prepared_controls.cl", hevdp_embedded_prepared_controls_cl()},
                                     {"reference_stage.cl", hevdp_embedded_reference_stage_cl()},
                                     {"structure_aware_stage.cl", hevdp_embedded_structure_aware_stage_cl()},
                                     {"line_stage.cl", hevdp_embedded_line_stage_cl()},
                                     {"plane_stage.cl", hevdp_embedded_plane_stage_cl()},
                                     {"uniform_violation.cl", hevdp_embedded_uniform_violation_cl()},
                                     model_source};
  if (!model_lanes.name.empty()) files.push_back(model_lanes);
  const std::string prefix = model.name();
  std::string top = fmt::format(
      "#pragma OPENCL EXTENSION cl_khr_fp64 : enable\n"
      "#define DP_N_GROUPS {0}\n"
      "#define DP_LANES {1}\n"
      "#define DP_MODEL_PREPARE_CONTROL {2}_prepare_control\n"
      "#define DP_MODEL_PREPARE_STATE {2}_prepare_state\n"
      "#define DP_MODEL_TRANSITION {2}_transition\n"
      "#define DP_MODEL_MEMORY_PENALTY {2}_memory_penalty\n"
      "#define DP_MODEL_N_INTERMEDIATE {3}\n"
      "#define DP_MODEL_N_STATE_INTERMEDIATE {4}\n"
      "#include \"dp_common.h\"\n"
      "#include \"{5}\"\n",
      n_groups, lanes, prefix, model.n_intermediate(), model.n_state_intermediate(), model_source.name);
  if (model.has_line_form()) {
    top += fmt::format(
        "#define DP_MODEL_LINE_COST {0}_line_cost\n"
        "#define DP_MODEL_LINE_NEXT {0}_line_next\n"
        "#define DP_MODEL_LINE_MEMORY {0}_line_memory\n",
        prefix);
  }
  if (model.has_plane_form())
    top += fmt::format(
        "#define DP_MODEL_PLANE_COST {0}_plane_cost\n"
        "#define DP_MODEL_PLANE_NEXT {0}_plane_next\n",
        prefix);
  if (lanes > 1 && (model.has_line_form() || model.has_plane_form())) {
    if (model_lanes.name.empty())
      throw std::logic_error("model '" + prefix + "' has the line or plane form but no lanes header");
    // the per-lane functions once more, on vectors (same names, overloaded)
    top += fmt::format("#include \"dp_vector_lanes.h\"\n#include \"dp_lanes.h\"\n#include \"{}\"\n", model_lanes.name);
  }
  top +=
      "#include \"prepared_controls.cl\"\n"
      "#include \"reference_stage.cl\"\n"
      "#include \"structure_aware_stage.cl\"\n"
      "#include \"line_stage.cl\"\n"
      "#include \"plane_stage.cl\"\n"
      "#include \"uniform_violation.cl\"\n";
  std::string out;
  expand(top, files, 0, out);
  return out;
}

}  // namespace hevdp::dp
