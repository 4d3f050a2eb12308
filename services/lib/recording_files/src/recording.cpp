#include "ddsbot_recording_files/recording.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <stdexcept>
#include <utility>

#include "file_forms.hpp"

namespace ddsbot::recording {

void Recording::add(std::string name, std::vector<double> values) {
  if (name.empty()) throw std::invalid_argument("a recording column needs a name");
  if (find(name) != nullptr) throw std::invalid_argument("column '" + name + "' is already there");
  if (!columns_.empty() && values.size() != rows()) {
    throw std::invalid_argument("column '" + name + "' has " + std::to_string(values.size()) +
                                " rows, the recording " + std::to_string(rows()));
  }
  names_.push_back(std::move(name));
  columns_.push_back(std::move(values));
}

const std::vector<double>* Recording::find(std::string_view name) const {
  const auto it = std::find(names_.begin(), names_.end(), name);
  return it == names_.end() ? nullptr : &columns_[static_cast<std::size_t>(it - names_.begin())];
}

const std::vector<double>& Recording::at(std::string_view name) const {
  const std::vector<double>* column = find(name);
  if (column == nullptr) {
    throw std::out_of_range("the recording has no column '" + std::string(name) + "'");
  }
  return *column;
}

std::string lower_extension(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  const std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

const char* to_string(VoltageApplied applied) {
  return applied == VoltageApplied::until_sample ? "until-sample" : "from-sample";
}

namespace {

// Regular files of bounded size only: a device never ends, a folder is no
// recording, and a wrong file of gigabytes would take the memory with it.
void check_readable(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (ec || !fs::exists(status)) {
    throw std::runtime_error(path + ": no such file");
  }
  if (fs::is_directory(status)) {
    throw std::runtime_error(path + ": is a folder; give the recording in it, such as " +
                             (fs::path(path) / "recording.mat").string());
  }
  if (!fs::is_regular_file(status)) {
    throw std::runtime_error(path + ": is not a regular file (a device or a pipe?)");
  }
  const std::uintmax_t size = fs::file_size(path, ec);
  if (!ec && size > kMaxRecordingBytes) {
    throw std::runtime_error(path + ": is " + std::to_string(size >> 20) +
                             " MiB; a recording may have at most " +
                             std::to_string(kMaxRecordingBytes >> 20) + " MiB");
  }
}

}  // namespace

Recording read_recording(const std::string& path) {
  check_readable(path);
  const std::string ext = lower_extension(path);
  if (ext == ".mat") return read_mat(path);
  if (ext == ".tsv" || ext == ".txt" || ext == ".csv") return read_tsv(path);
  throw std::runtime_error(path + ": unknown recording type '" + ext +
                           "' (expected .tsv, .txt, .csv or .mat)");
}

}  // namespace ddsbot::recording
