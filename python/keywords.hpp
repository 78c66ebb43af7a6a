// Python's keyword arguments for the application layer's requests: one
// keyword per request field, named as the field's id (app/requests.hpp), so
// that an error about {soc_grid} names the keyword soc_grid. The values are
// converted here; their checks are the requests' own (app/p2_setup.cpp, ...).
#pragma once

#include <pybind11/pybind11.h>

#include <string>

#include "app/requests.hpp"

namespace hevdp::python {

// Sets each keyword's field; TypeError for a keyword the command does not
// take or a value of the wrong type.
void set_keywords(app::SolveRequest& request, const pybind11::dict& keywords, const std::string& command);
void set_keywords(app::ShevSolveRequest& request, const pybind11::dict& keywords, const std::string& command);
void set_keywords(app::StudyRequest& request, const pybind11::dict& keywords, const std::string& command);
void set_keywords(app::SweepRequest& request, const pybind11::dict& keywords, const std::string& command);
void set_keywords(app::TuneRequest& request, const pybind11::dict& keywords, const std::string& command);

// The keywords of `command` (solve, solve-shev, study, sweep, tune): a list of
// {name, default, type}, the default as the request has it (None when unset).
pybind11::list keyword_table(const std::string& command);

}  // namespace hevdp::python
