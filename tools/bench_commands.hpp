#pragma once
// The modes of svogi bench, each a subcommand of its own with its own options, as git's and
// cmake's are (docs/usage.md): the matrix, the scale curve, the cell list and the summary
// (tools/cmd_bench.cpp), and the suites that measure one question each
// (tools/cmd_bench_suites.cpp).

#include <string>

namespace CLI {
class App;
}

namespace svogi::tools {

/// `bench matrix`, `bench scale`, `bench list-cells` and `bench summarize`.
void addBenchMatrixCommands(CLI::App& bench);
/// `bench stability`, `bench stage-plan`, `bench voxelizers` and `bench dynamic`.
void addBenchSuiteCommands(CLI::App& bench);

/// `given`, or Sponza's glTF in ../shared/scenes/sponza beside the source folder when empty.
std::string benchSponzaPath(const std::string& given);

/// Checks, before any work, that `out` can be the mode's output folder and that it is not one
/// of the files read (docs/usage.md, "Outputs"); throws svogi::Error naming --out.
void checkBenchOutput(const std::string& out, const std::string& input = {});

}  // namespace svogi::tools
