// `mvskel version`: build facts a bug report needs.
#include <iostream>

#include <Eigen/Core>
#include <opencv2/core/version.hpp>

#include "subcommand.hpp"

namespace mvskel::cli {
namespace {
const cli::Registration reg{{"version", "Print the version and the libraries it was built with",
  [](CLI::App&) -> std::function<int()> {
    return [] {
      std::cout << "mvskel " MVSKEL_VERSION "\nEigen " << EIGEN_WORLD_VERSION << "." << EIGEN_MAJOR_VERSION << "."
                << EIGEN_MINOR_VERSION << "\nOpenCV " << CV_VERSION << "\n";
      return 0;
    };
  }}};
}  // namespace
}  // namespace mvskel::cli
