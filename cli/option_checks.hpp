// Checks of numeric options. CLI11's Range lets NaN through (every comparison
// with it is false) and prints its bounds with six decimals, so these state
// the accepted range in the option's own terms and refuse NaN and infinity.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace hevdp::cli {

// A finite number in [lo, hi]; `range` says it in words ("within [0, 1]").
CLI::Validator finite_within(double lo, double hi, const std::string& range);
// A comma-separated list of numbers; an empty item ("1,,2") is refused
// (CLI11's own delimiter split would drop it). Their values are the request's
// to check (app/sweep_tune.cpp).
CLI::Validator number_list();
// The items of a comma-separated list, empty ones kept.
std::vector<std::string> comma_items(const std::string& text);
// An OpenCL device number: digits only (0, 1, ...).
CLI::Validator device_number();

}  // namespace hevdp::cli
