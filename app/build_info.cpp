#include "app/build_info.hpp"

namespace hevdp::app {

std::string version_text() { return std::string("hevdp ") + hevdp_version() + " (revision " + hevdp_revision() + ")"; }

nlohmann::ordered_json build_info_json() { return {{"version", hevdp_version()}, {"revision", hevdp_revision()}}; }

}  // namespace hevdp::app
