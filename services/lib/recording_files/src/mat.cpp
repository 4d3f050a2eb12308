// MAT v5 through matio: what MATLAB's load() and Octave read. The layout
// follows the course's stepData.mat (an N x 3 `data` of t, V, omega) so that a
// student's scripts from course §3.3 run unchanged on a recording.
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "ddsbot_core/side.hpp"
#include "ddsbot_recording_files/columns.hpp"
#include "file_forms.hpp"
#include "matio_library.hpp"

namespace ddsbot::recording {

namespace {

struct MatCloser {
  void operator()(mat_t* mat) const { matio().close(mat); }
};
struct VarFreer {
  void operator()(matvar_t* var) const { matio().var_free(var); }
};
using MatFile = std::unique_ptr<mat_t, MatCloser>;
using MatVar = std::unique_ptr<matvar_t, VarFreer>;

// MATLAB's rule (isvarname): a letter, then letters, digits or '_', at most 63.
bool valid_identifier(const std::string& name) {
  if (name.empty() || name.size() > 63 || !std::isalpha(static_cast<unsigned char>(name[0]))) {
    return false;
  }
  for (char c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  }
  return true;
}

const char* data_name(core::Side side) { return side == core::Side::left ? "data" : "data_right"; }

// Column-major, as MAT files store matrices: element (row, col) at row + rows*col.
void write_matrix(mat_t* mat, const std::string& path, const char* name,
                  const std::vector<double>& values, std::size_t rows, std::size_t cols) {
  std::size_t dims[2] = {rows, cols};
  // matio copies the data (no MAT_F_DONT_COPY_DATA), so handing it a const buffer is safe.
  MatVar var(matio().var_create(name, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims,
                           const_cast<double*>(values.data()), 0));
  if (!var || matio().var_write(mat, var.get(), MAT_COMPRESSION_NONE) != 0) {
    throw std::runtime_error(path + ": matio could not write variable '" + name + "'");
  }
}

// One wheel's N x 3 [t, voltage, velocity], when the recording has those columns.
void write_wheel_data(mat_t* mat, const std::string& path, const Recording& recording,
                      core::Side side) {
  const std::vector<double>* t = recording.find(column::kTime);
  const std::vector<double>* v = recording.find(column::wheel(side, column::kVoltage));
  const std::vector<double>* w = recording.find(column::wheel(side, column::kVelocity));
  if (t == nullptr || v == nullptr || w == nullptr) return;
  const std::size_t n = recording.rows();
  std::vector<double> values;
  values.reserve(3 * n);
  for (const auto* column : {t, v, w}) values.insert(values.end(), column->begin(), column->end());
  write_matrix(mat, path, data_name(side), values, n, 3);
}

std::string shape(const matvar_t& var) {
  std::string text;
  for (int d = 0; d < var.rank; ++d) {
    text += (d ? " x " : "") + std::to_string(var.dims[d]);
  }
  return text;
}

std::vector<double> real_values(const matvar_t& var, const std::string& path) {
  if (var.isComplex) {
    throw std::runtime_error(path + ": variable '" + var.name + "' is complex");
  }
  const std::size_t n = var.rank == 2 ? var.dims[0] * var.dims[1] : 0;
  if (var.class_type == MAT_C_DOUBLE) {
    const double* data = static_cast<const double*>(var.data);
    return std::vector<double>(data, data + n);
  }
  if (var.class_type == MAT_C_SINGLE) {
    const float* data = static_cast<const float*>(var.data);
    return std::vector<double>(data, data + n);
  }
  throw std::runtime_error(path + ": variable '" + std::string(var.name) +
                           "' is not double or single (convert it with double(...))");
}

bool is_vector(const matvar_t& var) {
  return var.rank == 2 && (var.dims[0] == 1 || var.dims[1] == 1) && var.dims[0] * var.dims[1] > 1;
}

// The course's `data` (or `data_right`): N x 3, columns t, V, omega.
void take_wheel_data(Recording& recording, const matvar_t& var, core::Side side,
                     const std::string& path) {
  if (var.rank != 2 || var.dims[1] != 3 || var.dims[0] < 1) {
    throw std::runtime_error(path + ": variable '" + std::string(var.name) + "' is " + shape(var) +
                             ", expected N x 3 (columns t, voltage, velocity, as the course's stepData.mat)");
  }
  const std::vector<double> values = real_values(var, path);
  const std::size_t n = var.dims[0];
  const auto column_of = [&](std::size_t c) {
    return std::vector<double>(values.begin() + static_cast<std::ptrdiff_t>(c * n),
                               values.begin() + static_cast<std::ptrdiff_t>((c + 1) * n));
  };
  if (recording.find(column::kTime) == nullptr) recording.add(column::kTime, column_of(0));
  recording.add(column::wheel(side, column::kVoltage), column_of(1));
  recording.add(column::wheel(side, column::kVelocity), column_of(2));
}

// The name of the MAT variable that says how the voltage is meant.
const char* const kVoltageAppliedVariable = "voltage_applied";

void write_text(mat_t* mat, const std::string& path, const char* name, const std::string& text) {
  std::size_t dims[2] = {1, text.size()};
  MatVar var(matio().var_create(name, MAT_C_CHAR, MAT_T_UINT8, 2, dims,
                           const_cast<char*>(text.data()), 0));
  if (!var || matio().var_write(mat, var.get(), MAT_COMPRESSION_NONE) != 0) {
    throw std::runtime_error(path + ": matio could not write variable '" + name + "'");
  }
}

// A char row vector's text (8- or 16-bit characters), "" for anything else.
std::string text_of(const matvar_t& var) {
  if (var.class_type != MAT_C_CHAR || var.rank != 2 || var.data == nullptr) return "";
  const std::size_t n = var.dims[0] * var.dims[1];
  std::string text;
  for (std::size_t i = 0; i < n; ++i) {
    const unsigned code = var.data_size == 2 ? static_cast<const std::uint16_t*>(var.data)[i]
                                             : static_cast<const std::uint8_t*>(var.data)[i];
    text += static_cast<char>(code < 128 ? code : '?');
  }
  return text;
}

}  // namespace

void write_mat(const Recording& recording, const std::string& path) {
  for (const std::string& name : recording.names()) {
    if (!valid_identifier(name) || name == "data" || name == "data_right" ||
        name == kVoltageAppliedVariable) {
      throw std::runtime_error(path + ": column '" + name +
                               "' cannot be a MATLAB variable (a letter, then letters, digits "
                               "or '_'; not data or data_right)");
    }
  }
  const std::string tmp_path = path + ".tmp";
  {
    MatFile mat(matio().create_ver(tmp_path.c_str(), nullptr, MAT_FT_MAT5));
    if (!mat) throw std::runtime_error(path + ": cannot create " + tmp_path);
    try {
      for (core::Side side : core::kSides) write_wheel_data(mat.get(), path, recording, side);
      write_text(mat.get(), path, kVoltageAppliedVariable, to_string(recording.voltage_applied));
      for (std::size_t c = 0; c < recording.names().size(); ++c) {
        write_matrix(mat.get(), path, recording.names()[c].c_str(), recording.columns()[c],
                     recording.rows(), 1);
      }
    } catch (...) {
      mat.reset();
      std::remove(tmp_path.c_str());
      throw;
    }
    // Mat_Close writes nothing more for v5 and reports no error, so a short
    // write shows as a failed Mat_VarWrite above.
  }
  replace_with_tmp(tmp_path, path);
}

Recording read_mat(const std::string& path) {
  MatFile mat(matio().open(path.c_str(), MAT_ACC_RDONLY));
  if (!mat) throw std::runtime_error(path + ": cannot open it as a MAT file (missing, or not MAT)");
  std::vector<MatVar> vars;
  while (matvar_t* var = matio().var_read_next(mat.get())) vars.emplace_back(var);

  const auto named = [&](const std::string& name) -> const matvar_t* {
    for (const MatVar& var : vars) {
      if (var->name != nullptr && name == var->name) return var.get();
    }
    return nullptr;
  };
  Recording recording;
  try {
    const matvar_t* t = named(column::kTime);
    if (t != nullptr && is_vector(*t)) {
      // This writer's files: one variable per column, every vector of t's length.
      for (const MatVar& var : vars) {
        const std::string name = var->name != nullptr ? var->name : "";
        if (name == "data" || name == "data_right" || !is_vector(*var)) continue;
        if (name == kVoltageAppliedVariable) continue;
        if (var->class_type != MAT_C_DOUBLE && var->class_type != MAT_C_SINGLE) continue;
        recording.add(name, real_values(*var, path));
      }
      recording.voltage_applied_because = "ddsbot's MAT variables";
    } else {
      // MATLAB's: the course's N x 3 matrices; other variables are the student's own.
      recording.voltage_applied = VoltageApplied::from_sample;
      recording.voltage_applied_because =
          "a MAT `data` matrix without ddsbot's voltage_applied: the course's Arduino loop "
          "records the voltage it just set";
      for (core::Side side : core::kSides) {
        if (const matvar_t* data = named(data_name(side))) {
          take_wheel_data(recording, *data, side, path);
        }
      }
    }
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  if (const matvar_t* applied = named(kVoltageAppliedVariable)) {
    const std::string text = text_of(*applied);
    if (text == to_string(VoltageApplied::until_sample)) {
      recording.voltage_applied = VoltageApplied::until_sample;
    } else if (text == to_string(VoltageApplied::from_sample)) {
      recording.voltage_applied = VoltageApplied::from_sample;
    } else {
      throw std::runtime_error(path + ": variable voltage_applied is '" + text +
                               "', expected 'until-sample' or 'from-sample'");
    }
    recording.voltage_applied_because = "the file's voltage_applied variable";
  }
  if (recording.find(column::kTime) == nullptr) {
    throw std::runtime_error(path +
                             ": no recording in it: neither a t_s vector nor an N x 3 "
                             "`data` (t, voltage, velocity, as the course's stepData.mat)");
  }
  return recording;
}

}  // namespace ddsbot::recording
