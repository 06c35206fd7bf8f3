#include "tools/bench_summary.hpp"

#include "core/error.hpp"
#include "core/output_files.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

namespace svogi::tools {

namespace fs = std::filesystem;

double recordMedian(const nlohmann::json& record, const char* key) {
    return record[key]["median"].get<double>();
}

namespace {

// Records written before step 13 name no host.
std::string hostName(const nlohmann::json& record) {
    return record.contains("host") ? record["host"].value("name", "unknown") : "unknown";
}

// "Hosts: a (cells 0, 2), b (cells 1, 3)." for a merged sweep; one host: its name.
std::string hostsLine(const std::vector<CellRecordFile>& files) {
    std::map<std::string, std::vector<int>> cells;
    for (const CellRecordFile& f : files)
        cells[hostName(f.record)].push_back(f.record["cell"]["index"].get<int>());
    std::string line = cells.size() == 1 ? "Host: " : "Hosts: ";
    bool firstHost = true;
    for (const auto& [host, indices] : cells) {
        line +=
            fmt::format("{}{} (cells {})", firstHost ? "" : ", ", host, fmt::join(indices, ", "));
        firstHost = false;
    }
    return line + ".\n\n";
}

// The value at `key` (a JSON pointer) as text, "absent" where the record has none.
std::string fieldText(const nlohmann::json& record, const nlohmann::json::json_pointer& key) {
    return record.contains(key) ? record[key].dump() : std::string("absent");
}

}  // namespace

std::string sweepDifference(const nlohmann::json& first, const nlohmann::json& record) {
    using Pointer = nlohmann::json::json_pointer;
    for (const char* key : {"/commit", "/sweep", "/warmup_frames", "/repeats", "/device/renderer",
                            "/device/version"}) {
        const Pointer p(key);
        const std::string a = fieldText(first, p), b = fieldText(record, p);
        if (a != b)
            return fmt::format("{} {} against {}", std::string(key).substr(1), b, a);
    }
    return {};
}

std::vector<CellRecordFile> readSweepRecords(const std::vector<fs::path>& folders) {
    SVOGI_CHECK(!folders.empty(), "bench summarize: no folder of cell records");
    std::vector<CellRecordFile> files;
    for (const fs::path& dir : folders) {
        SVOGI_CHECK(fs::is_directory(dir), "bench: {} is not a folder of cell records",
                    dir.string());
        std::vector<fs::path> paths;
        for (const auto& entry : fs::directory_iterator(dir)) {
            const std::string name = entry.path().filename().string();
            if (name.starts_with("cell_") && entry.path().extension() == ".json")
                paths.push_back(entry.path());
        }
        std::sort(paths.begin(), paths.end());  // the same first record on every file system
        for (const fs::path& path : paths) {
            std::ifstream f(path);
            nlohmann::json j = nlohmann::json::parse(f, nullptr, false);
            SVOGI_CHECK(!j.is_discarded() && j.is_object() && j.value("schema", "") == kCellSchema,
                        "bench: {} is not a {} record", path.string(), kCellSchema);
            files.push_back({path, std::move(j)});
        }
    }
    if (files.empty()) {
        std::string names;
        for (const fs::path& dir : folders)
            names += (names.empty() ? "" : ", ") + dir.string();
        throw Error(fmt::format("bench: no cell records in {}", names));
    }
    // The first folder's first record is the sweep the others must belong to.
    const CellRecordFile& reference = files.front();
    std::map<int, const CellRecordFile*> byCell;
    for (const CellRecordFile& f : files) {
        const std::string difference = sweepDifference(reference.record, f.record);
        SVOGI_CHECK(difference.empty(),
                    "bench summarize: {} is from another sweep than {} ({}): summarize each "
                    "sweep into its own folder",
                    f.path.string(), reference.path.string(), difference);
        const int index = f.record["cell"]["index"].get<int>();
        const auto [at, inserted] = byCell.emplace(index, &f);
        SVOGI_CHECK(inserted, "bench summarize: cell {} is in both {} and {}", index,
                    at->second->path.string(), f.path.string());
    }
    std::sort(files.begin(), files.end(), [](const CellRecordFile& a, const CellRecordFile& b) {
        return a.record["cell"]["index"].get<int>() < b.record["cell"]["index"].get<int>();
    });
    return files;
}

// "compact bricks" for an octree cell of a brick format other than rgba16f, else empty (records
// before step 14 have no brick format).
std::string brickFormatNote(const nlohmann::json& cell) {
    const std::string format = cell.value("brick_format", std::string("rgba16f"));
    return format == "rgba16f" ? std::string() : format + " bricks";
}

// A cell's volume as the tables name it: "octree (compact bricks)".
std::string volumeLabel(const nlohmann::json& cell) {
    const std::string note = brickFormatNote(cell);
    return cell["volume"].get<std::string>() + (note.empty() ? note : " (" + note + ")");
}

void writeSummary(const fs::path& out, const std::vector<fs::path>& folders) {
    const std::vector<CellRecordFile> files = readSweepRecords(folders);

    std::ostringstream csv;
    csv << "index,scene,resolution,volume,filtering,setting,width,height,frame_ms,frame_p25,"
           "frame_p75,static_build_ms,relight_ms,trace_ms,voxel_structure_bytes,total_bytes,"
           "bytes_per_occupied_voxel,occupied_voxels,mean_r,mean_g,mean_b,device,commit,host,"
           "brick_format\n";
    for (const CellRecordFile& f : files) {
        const nlohmann::json& r = f.record;
        const auto& c = r["cell"];
        csv << fmt::format(
            "{},{},{},{},{},{},{},{},{:.3f},{:.3f},{:.3f},{:.3f},{:.3f},{:.3f},{},{},{},{},{:.6f},"
            "{:.6f},{:.6f},\"{}\",{},\"{}\",{}\n",
            c["index"].get<int>(), c["scene"].get<std::string>(), c["resolution"].get<int>(),
            c["volume"].get<std::string>(), c["filtering"].get<std::string>(),
            c["setting"].get<std::string>(), c["width"].get<int>(), c["height"].get<int>(),
            recordMedian(r, "frame_ms"), r["frame_ms"]["p25"].get<double>(),
            r["frame_ms"]["p75"].get<double>(), recordMedian(r, "static_build_ms"),
            recordMedian(r, "relight_ms"), recordMedian(r, "trace_ms"),
            r["voxel_structure_bytes"].get<std::size_t>(), r["total_bytes"].get<std::size_t>(),
            r["bytes_per_occupied_voxel"].is_null()
                ? std::string()
                : fmt::format("{:.1f}", r["bytes_per_occupied_voxel"].get<double>()),
            r["occupancy"]["occupied_voxels"].get<std::size_t>(),
            r["image_mean_rgb"][0].get<double>(), r["image_mean_rgb"][1].get<double>(),
            r["image_mean_rgb"][2].get<double>(), r["device"]["renderer"].get<std::string>(),
            r["commit"].get<std::string>(), hostName(r),
            c.value("brick_format", std::string("rgba16f")));
    }

    std::ostringstream md;
    const nlohmann::json& first = files.front().record;
    md << fmt::format(
        "# svogi bench\n\nDevice: {} ({}); commit {}; {} warm-up frame(s), {} repeats per cell; "
        "times are medians in ms of glFinish-bracketed wall time [p25, p75].\n\n",
        first["device"]["renderer"].get<std::string>(),
        first["device"]["version"].get<std::string>(), first["commit"].get<std::string>(),
        first["warmup_frames"].get<int>(), first["repeats"].get<int>());
    md << hostsLine(files);
    md << "## Cells\n\n| # | scene | res | volume | filtering | setting | static build | relight "
          "| trace | frame | voxel MiB | B / occupied voxel |\n|---|---|---|---|---|---|---|---|---"
          "|---|---|---|\n";
    for (const CellRecordFile& f : files) {
        const nlohmann::json& r = f.record;
        const auto& c = r["cell"];
        md << fmt::format(
            "| {} | {} | {} | {} | {} | {} | {:.1f} | {:.1f} | {:.1f} | {:.1f} [{:.1f}, {:.1f}] | "
            "{:.1f} | {} |\n",
            c["index"].get<int>(), c["scene"].get<std::string>(), c["resolution"].get<int>(),
            volumeLabel(c), c["filtering"].get<std::string>(), c["setting"].get<std::string>(),
            recordMedian(r, "static_build_ms"), recordMedian(r, "relight_ms"),
            recordMedian(r, "trace_ms"), recordMedian(r, "frame_ms"),
            r["frame_ms"]["p25"].get<double>(), r["frame_ms"]["p75"].get<double>(),
            static_cast<double>(r["voxel_structure_bytes"].get<std::size_t>()) / 1048576.0,
            r["bytes_per_occupied_voxel"].is_null()
                ? std::string("-")
                : fmt::format("{:.0f}", r["bytes_per_occupied_voxel"].get<double>()));
    }

    // Octree over dense, same scene, resolution, setting and filtering: the same features.
    md << "\n## Octree / dense, same run\n\nRatios of medians (the octree over the dense volume "
          "with the same filtering); below 1: the octree is cheaper.\n\n| scene | res | "
          "setting | filtering | static build | relight | trace | frame | voxel memory "
          "|\n|---|---|---|---|---|---|---|---|---|\n";
    for (const CellRecordFile& octFile : files) {
        const nlohmann::json& oct = octFile.record;
        const auto& oc = oct["cell"];
        if (oc["volume"] != "octree")
            continue;
        for (const CellRecordFile& denFile : files) {
            const nlohmann::json& den = denFile.record;
            const auto& dc = den["cell"];
            if (dc["volume"] != "dense" || dc["scene"] != oc["scene"] ||
                dc["resolution"] != oc["resolution"] || dc["setting"] != oc["setting"] ||
                dc["filtering"] != oc["filtering"])
                continue;
            auto ratio = [&](const char* key) {
                const double d = recordMedian(den, key);
                return d > 0.0 ? fmt::format("{:.2f}", recordMedian(oct, key) / d)
                               : std::string("-");
            };
            md << fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {:.2f} |\n",
                              oc["scene"].get<std::string>(), oc["resolution"].get<int>(),
                              oc["setting"].get<std::string>() +
                                  (brickFormatNote(oc).empty() ? "" : ", " + brickFormatNote(oc)),
                              dc["filtering"].get<std::string>(), ratio("static_build_ms"),
                              ratio("relight_ms"), ratio("trace_ms"), ratio("frame_ms"),
                              static_cast<double>(oct["voxel_structure_bytes"].get<std::size_t>()) /
                                  static_cast<double>(std::max<std::size_t>(
                                      den["voxel_structure_bytes"].get<std::size_t>(), 1)));
        }
    }
    OutputFiles outputs;  // both or neither
    outputs.write(out / "summary.csv", csv.str());
    outputs.write(out / "summary.md", md.str());
    outputs.commit();
    std::printf("wrote %s and %s (%zu cells from %zu folder(s))\n",
                (out / "summary.md").string().c_str(), (out / "summary.csv").string().c_str(),
                files.size(), folders.size());
}

}  // namespace svogi::tools
