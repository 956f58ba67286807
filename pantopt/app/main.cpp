#include <glog/logging.h>

#include "pantopt/app/cli.hpp"

int main(int argc, char** argv) {
  // Ceres logs its line searches' internal warnings through glog ("Trying to extract roots from
  // a constant polynomial"), which would land on a user's terminal among pantopt's own messages
  // and break the live status line; pantopt reports a fit that did not converge itself.
  FLAGS_minloglevel = google::GLOG_ERROR;
  return pantopt::app::run_cli(argc, argv);
}
