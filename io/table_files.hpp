// One writer for result tables: a Table (io/storage.hpp, first column time) as an OpenSim
// .sto file and as CSV, the pair `girdle solve`, `girdle paths --moment-arms` and
// `girdle id` write. Each file is written under NAME.partial and renamed (io/output_file.hpp).
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include "io/storage.hpp"

namespace girdle {

/// The table with columns time, labels… from per-frame values (labels × frames).
Table tableOfFrames(const Eigen::VectorXd& time, const std::vector<std::string>& labels,
                    const Eigen::MatrixXd& columns_by_frame);
/// CSV text (io/csv.hpp): the labels, then one row per frame at 10 significant digits (nan/inf
/// as such).
std::string csvText(const Table& table);
/// Writes `base`.sto (header line `name`) and/or `base`.csv; `base` has no extension.
void writeTableFiles(const std::filesystem::path& base, const Table& table, const std::string& name, bool sto = true,
                     bool csv = true);

}  // namespace girdle
