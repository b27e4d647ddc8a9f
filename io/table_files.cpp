#include "io/table_files.hpp"

#include "io/csv.hpp"
#include "io/output_file.hpp"

namespace girdle {

Table tableOfFrames(const Eigen::VectorXd& time, const std::vector<std::string>& labels,
                    const Eigen::MatrixXd& columns_by_frame) {
  Table t;
  t.labels.push_back("time");
  t.labels.insert(t.labels.end(), labels.begin(), labels.end());
  t.data.resize(time.size(), static_cast<Eigen::Index>(labels.size()) + 1);
  t.data.col(0) = time;
  t.data.rightCols(static_cast<Eigen::Index>(labels.size())) = columns_by_frame.transpose();
  return t;
}

std::string csvText(const Table& t) {
  CsvWriter csv(significantDigits(10));
  csv.record(t.labels);
  for (int r = 0; r < t.rows(); ++r) {
    for (int c = 0; c < t.columns(); ++c) csv.field(t.data(r, c));
    csv.endRecord();
  }
  return csv.text();
}

void writeTableFiles(const std::filesystem::path& base, const Table& table, const std::string& name, bool sto,
                     bool csv) {
  if (sto) writeStorage(base.string() + ".sto", table, name);
  if (csv) writeFileAtomically(base.string() + ".csv", csvText(table));
}

}  // namespace girdle
