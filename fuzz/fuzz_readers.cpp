// libFuzzer entry point for girdle's readers (issue 18): one binary per reader, chosen at
// compile time by GIRDLE_FUZZ_READER (fuzz/CMakeLists.txt). Each input is handed to the reader
// as a whole file; an error the reader throws (std::exception) is the expected answer to a bad
// file, and anything else — a crash, a sanitizer report, a hang past -timeout, memory past
// -rss_limit_mb — is a finding. scripts/fuzz.sh builds and runs them.
#include <unistd.h>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>

#include "emg/emg_table.hpp"
#include "io/measured_load_reader.hpp"
#include "io/model_reader.hpp"
#include "io/opensim_setup.hpp"
#include "io/osim_reader.hpp"
#include "io/storage.hpp"
#include "motion/measured_input.hpp"
#include "study/study_file.hpp"

namespace {

/// Readers that take a path get the input as a file of this name (one per process).
std::string inputFile(const std::string& text, const char* extension) {
  static const std::string path =
      (std::filesystem::temp_directory_path() / ("girdle-fuzz-" + std::to_string(getpid()) + extension)).string();
  std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
  return path;
}

void read(const std::string& text) {
  using namespace girdle;
#if GIRDLE_FUZZ_READER == 1
  readMusculoskeletalModelString(text, "fuzz.yaml");
#elif GIRDLE_FUZZ_READER == 2
  readOsimString(text, "fuzz.osim");
#elif GIRDLE_FUZZ_READER == 3
  readStorageString(text, "fuzz.sto");
#elif GIRDLE_FUZZ_READER == 4
  motion::readAngleText(text, "fuzz.mot");
#elif GIRDLE_FUZZ_READER == 5
  motion::readMarkerText(text, "fuzz.trc");
#elif GIRDLE_FUZZ_READER == 6
  motion::readMarkerText(text, "fuzz.csv");
#elif GIRDLE_FUZZ_READER == 7
  readMeasuredLoad(inputFile(text, ".txt"));
#elif GIRDLE_FUZZ_READER == 8
  study::readStudyFile(inputFile(text, ".yaml"));
#elif GIRDLE_FUZZ_READER == 9
  readOpenSimSetup(inputFile(text, ".xml"));
#elif GIRDLE_FUZZ_READER == 10
  emg::readEmgTable(inputFile(text, ".csv"));
#else
#error "GIRDLE_FUZZ_READER must name a reader (fuzz/CMakeLists.txt)"
#endif
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    read(std::string(reinterpret_cast<const char*>(data), size));
  } catch (const std::exception&) {
    // A refused file: what a reader should do with most of these inputs.
  }
  return 0;
}
