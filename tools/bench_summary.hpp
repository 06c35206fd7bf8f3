#pragma once
// `svogi bench summarize`: summary.md and summary.csv over the cell records of one sweep, read
// from one folder or merged from the folders of many jobs and hosts (a Slurm array, GNU
// parallel; bench/README.md, "Sweeps on many machines"). Records merge only when they are one
// sweep: the same commit, the same run settings (the matrix the cells were numbered in, warm-up
// frames, repeats) and the same device; each cell once. Anything else is refused with the file
// that differs and how, since a summary pairs the octree's and the dense volume's cells and
// ratios of times from other code, settings or devices would mean nothing.

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace svogi::tools {

/// The schema of a cell record (docs/schemas/bench_cell.schema.json).
inline constexpr const char* kCellSchema = "svogi-bench-cell/1";

/// The median of a record's timing `key` ("frame_ms", "trace_ms", ...).
double recordMedian(const nlohmann::json& record, const char* key);

/// One record and the file it came from.
struct CellRecordFile {
    std::filesystem::path path;
    nlohmann::json record;
};

/// Every cell_*.json in `folders`, ordered by cell index. Throws svogi::Error naming the file
/// for a record of another schema, a cell found twice, or a record of another sweep than the
/// first (sweepDifference), and for folders with no record at all.
std::vector<CellRecordFile> readSweepRecords(const std::vector<std::filesystem::path>& folders);

/// How `record` differs from `first` in what makes a sweep ("commit abc against def"), or empty
/// when both belong to the same sweep. Compared: the commit, the sweep settings ("sweep": the
/// matrix and the frames), warm-up frames, repeats and the device's renderer and version; the
/// host and its job are what may differ.
std::string sweepDifference(const nlohmann::json& first, const nlohmann::json& record);

/// Writes summary.md and summary.csv into `out` over the records of `folders` (readSweepRecords);
/// both files or neither.
void writeSummary(const std::filesystem::path& out,
                  const std::vector<std::filesystem::path>& folders);

}  // namespace svogi::tools
