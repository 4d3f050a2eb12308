#include "ddsbot_recording_files/recording_folder.hpp"

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace ddsbot::recording {

namespace fs = std::filesystem;

namespace {

// What `ddsbot sysid` and `ddsbot plot` write beside a recording.
const char* const kDerivedFiles[] = {
    "identified.yaml", "open_loop.png", "open_loop.svg", "closed_loop.png", "closed_loop.svg",
    "path.png",        "path.svg",      "path.gif",      "path.html",
};

}  // namespace

std::vector<std::string> recording_files_in(const std::string& dir) {
  std::vector<std::string> found;
  std::error_code ec;
  for (const char* name : {kMcapFile, kTsvFile, kMatFile, kSummaryFile}) {
    if (fs::exists(fs::path(dir) / name, ec)) found.emplace_back(name);
  }
  return found;
}

std::optional<std::string> recorded_run_id(const std::string& dir) {
  // A line "run_id: ID" of the summary; read by hand, so that this library
  // needs no YAML parser for one key the recorder itself wrote.
  std::ifstream in(fs::path(dir) / kSummaryFile);
  std::string line;
  const std::string key = "run_id: ";
  while (std::getline(in, line)) {
    if (line.rfind(key, 0) != 0) continue;
    std::string id = line.substr(key.size());
    const std::size_t comment = id.find(" #");
    if (comment != std::string::npos) id.erase(comment);
    while (!id.empty() && (id.back() == ' ' || id.back() == '"')) id.pop_back();
    if (!id.empty() && id.front() == '"') id.erase(0, 1);
    return id;
  }
  return std::nullopt;
}

std::string check_out_folder(const std::string& dir, const std::string& run_id, bool force) {
  const std::vector<std::string> files = recording_files_in(dir);
  if (files.empty() || force) return "";
  const std::optional<std::string> recorded = recorded_run_id(dir);
  if (recorded && !run_id.empty() && *recorded == run_id) return "";
  std::string list;
  for (const std::string& f : files) list += (list.empty() ? "" : ", ") + f;
  return dir + " already holds a recording (" + list +
         (recorded ? ", of run " + *recorded : std::string()) +
         "): record into another folder, or give --force to replace it";
}

std::vector<std::string> remove_derived_files(const std::string& dir) {
  std::vector<std::string> removed;
  for (const char* name : kDerivedFiles) {
    std::error_code ec;
    if (fs::remove(fs::path(dir) / name, ec)) removed.emplace_back(name);
  }
  return removed;
}

void write_whole_file(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << text;
    if (!out.flush()) {
      std::error_code ignored;
      fs::remove(tmp, ignored);
      throw std::runtime_error("cannot write " + tmp);
    }
  }
  fs::rename(tmp, path);  // throws with the reason
}

}  // namespace ddsbot::recording
