// probes.csv: time series of global diagnostics and of the fluid at the case's probe points.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "case/case.hpp"
#include "io/summary.hpp"

namespace ghostfsi {

class Simulation;

class ProbeRecorder {
 public:
  ProbeRecorder(const Case& c, const std::filesystem::path& out_dir);
  void sample(const Simulation& sim);
  void resume(std::vector<double> rows) { rows_ = std::move(rows); }
  [[nodiscard]] const std::vector<double>& rows() const { return rows_; }
  [[nodiscard]] std::size_t num_columns() const { return columns_.size(); }
  [[nodiscard]] double last_time() const;
  void write() const;  // atomically rewrites probes.csv with every row so far
  // The oscillation and final-value metrics of the case, from the recorded columns.
  void add_analysis(io::Summary& summary) const;
  // Index of a column; throws CaseError listing the columns if there is none of that name.
  [[nodiscard]] std::size_t column(const std::string& name, const std::string& key) const;

 private:
  const Case& case_;
  void sample_moments(const Simulation& sim);
  void sample_forces(const Simulation& sim);
  std::vector<ProbeSpec> probes_;
  std::vector<std::string> columns_;
  std::vector<double> rows_;  // row-major, columns_.size() per row
  std::filesystem::path file_;
};

}  // namespace ghostfsi
