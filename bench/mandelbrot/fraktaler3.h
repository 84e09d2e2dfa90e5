// glint_bench_mandelbrot --fraktaler3 BINARY: the deep-zoom locations rendered
// alternately by glint and by Fraktaler-3's batch renderer (built by
// bench/mandelbrot/fraktaler3.sh), with the ratio of their times.
#pragma once

#include <string>

namespace glint::bench {

struct Fraktaler3Options {
  std::string binary;        // Fraktaler-3 built by fraktaler3.sh
  std::string glint_cli;     // glint's CLI, also timed from the location file to a PNG; empty: not
  std::string tuned_wisdom;  // a wisdom file tuned by its -B; empty: its default wisdom only
  std::string locations;     // folder of the location files
  std::string only;          // one location file; empty: all
  int size = 1024;
  int rounds = 3;
  double timeout_seconds = 200;  // a peer run still going is stopped and counted as at least this long
};

// Prints one line per location and returns the process's exit status.
int compare_with_fraktaler3(const Fraktaler3Options& options);

}  // namespace glint::bench
