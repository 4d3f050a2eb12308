#include "ddsbot_recording/recording.hpp"

#include <algorithm>
#include <cctype>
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

Recording read_recording(const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext == ".mat") return read_mat(path);
  if (ext == ".tsv" || ext == ".txt" || ext == ".csv") return read_tsv(path);
  throw std::runtime_error(path + ": unknown recording type '" + ext +
                           "' (expected .tsv, .txt, .csv or .mat)");
}

}  // namespace ddsbot::recording
