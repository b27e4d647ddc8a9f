#include "emg/emg_table.hpp"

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
  // The reader keeps bad rows as issues (measured motions may be interpolated); EMG may not.
  if (!t.issues.empty()) throw EmgError(t.issues.front().message);
  if (!t.values.allFinite()) throw EmgError(path + ": missing or non-finite values");
  if (t.time.size() < 3) throw EmgError(path + ": fewer than 3 samples");
  return {path, t.time, t.columns, t.values};
}

}  // namespace girdle::emg
