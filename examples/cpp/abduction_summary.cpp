// A user's analysis program: solve the default abduction on the built-in Quental model and
// print the peak DLTa force and the peak GH reaction, then the same with SUPR disabled.
// Built against the installed package (examples/cpp/CMakeLists.txt).
#include <cstdio>

#include "io/builtin_models.hpp"
#include "motion/abduction.hpp"
#include "optim/sharing_analysis.hpp"

int main() {
  const girdle::MusculoskeletalModel model = girdle::loadMusculoskeletalModel("quental2012");
  const girdle::motion::Motion motion = girdle::motion::generateAbduction(model.skeleton(), {});
  for (const bool without_supraspinatus : {false, true}) {
    girdle::AnalysisOptions options;
    if (without_supraspinatus) options.disabled_segments = {"SUPR"};
    const girdle::SharingAnalysis a = girdle::analyseSharing(model, motion, options);
    const nlohmann::json s = girdle::analysisSummary(a);
    std::printf("%-18s status %s, peak DLTa %.1f N, peak GH %.1f %% BW\n",
                without_supraspinatus ? "without SUPR" : "intact", s["status"].get<std::string>().c_str(),
                s["peak_muscle_force_N"]["DLTa"].get<double>(), s["peak_reaction_BW"]["GH"].get<double>());
    if (!a.solution.success()) return 1;
  }
  return 0;
}
