// `girdle study plan`: a study file becomes a run folder —
//   study.yaml     a copy of the study file, for the record
//   subjects.csv   the subject table: subject, motion, variant, one column per setting key
//   manifest.json  what the run needs (model, outputs, timeout) and where it came from
//                  (seed, method, girdle version, SHA-256 of study file, model, motions, table)
//   motions.json   time and humeral elevation of each motion's frames (if it has a humerus)
// `study run`, `merge`, `slurm` and `sensitivity` read only the run folder.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "study/study_file.hpp"
#include "study/text_table.hpp"

namespace girdle::study {

struct Subject {
  std::string id, motion, variant;
  std::vector<Setting> settings;  ///< the study's common settings, then the subject's own
};

/// Subjects in table order: each variant (or sample) × each motion.
std::vector<Subject> planSubjects(const StudySpec& spec);
TextTable subjectTable(const std::vector<Subject>& subjects);
/// The inverse of subjectTable (an empty field: the key is not set for that subject).
std::vector<Subject> subjectsFromTable(const TextTable& table, const std::string& source);

/// Writes the run folder (creating it; refusing one that already has a plan, so a rerun of
/// `plan` cannot silently replace the subjects of results already there).
void writePlan(const StudySpec& spec, const std::string& run_dir, const std::string& girdle_version);

/// manifest.json of a run folder, checked: throws StudyError if missing or if subjects.csv no
/// longer has the hash recorded in it.
nlohmann::json readManifest(const std::string& run_dir);
/// subjects.csv of a run folder.
std::vector<Subject> readSubjects(const std::string& run_dir);

}  // namespace girdle::study
