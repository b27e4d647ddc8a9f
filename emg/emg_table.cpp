#include "emg/emg_table.hpp"

#include <unordered_map>

#include "emg/emg_onoff.hpp"
#include "motion/measured_input.hpp"

namespace girdle::emg {

EmgTable readEmgTable(const std::string& path) {
  motion::SampledTable t;
  try {
    t = motion::readAngleFile(path, motion::AngleReadOptions{false});
  } catch (const std::exception& e) {
    throw EmgError(e.what());
  }
  // The reader keeps bad rows as issues (measured motions may be interpolated); EMG may not,
  // so the issue's "treated as missing" is replaced by what happens here: the command stops.
  if (!t.issues.empty()) {
    std::string m = t.issues.front().message;
    for (const char* tail :
         {": all its values are treated as missing", ": treated as missing", ": the row is not used as a frame"})
      if (const auto at = m.rfind(tail); at != std::string::npos && at + std::string(tail).size() == m.size())
        m.erase(at);
    throw EmgError(m + " (an EMG file may have no missing or bad value)");
  }
  if (t.columns.empty()) throw EmgError(path + ": no channel (the file has only its time column)");
  std::unordered_map<std::string, std::size_t> first;  // (a pairwise check took minutes for 10^5 channels)
  for (std::size_t j = 0; j < t.columns.size(); ++j)
    if (const auto [at, fresh] = first.emplace(t.columns[j], j); !fresh)
      throw EmgError(path + ": two channels are named '" + t.columns[j] + "' (columns " +
                     std::to_string(at->second + 2) + " and " + std::to_string(j + 2) + ")");
  if (!t.values.allFinite()) throw EmgError(path + ": missing or non-finite values");
  if (t.time.size() < 3) throw EmgError(path + ": fewer than 3 samples");
  return {path, t.time, t.columns, t.values};
}

}  // namespace girdle::emg
