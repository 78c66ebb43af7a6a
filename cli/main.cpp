#include "cli/app.hpp"

int main(int argc, char** argv) { return hevdp::cli::run(argc, argv); }
