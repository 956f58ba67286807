#include "pantopt/app/cli.hpp"

int main(int argc, char** argv) { return pantopt::app::run_cli(argc, argv); }
