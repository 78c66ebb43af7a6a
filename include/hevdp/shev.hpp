// The series-hybrid benchmark on the engine (in hevdp::p2's library): its
// data (the built-in copy or a folder laid out as ../shared/data/shev), the
// three experiments and their solves (docs/shev.md, docs/api.md).
#pragma once

#include "hevdp/engine.hpp"
#include "model/shev/shev_data.hpp"     // ShevData, builtin_shev_data, load_shev_data_dir
#include "model/shev/shev_problem.hpp"  // Experiment, ShevOptions, build_shev_problem
#include "model/shev/shev_solve.hpp"    // ShevSolver, ShevRun, ShevSummary, published_evaluation
