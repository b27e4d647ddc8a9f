#include "motion/marker_locations.hpp"

#include "io/table_files.hpp"
#include "multibody/assembly.hpp"
#include "multibody/workspace.hpp"

namespace girdle::motion {

Table markerLocations(const Model& model, const Motion& m) {
  const auto& landmarks = model.landmarks();
  std::vector<std::string> labels;
  for (const Landmark& l : landmarks)
    for (const char* axis : {"_tx", "_ty", "_tz"}) labels.push_back(l.name + axis);
  Eigen::MatrixXd columns(static_cast<Eigen::Index>(labels.size()), m.frames());
  Workspace ws(model);
  for (int k = 0; k < m.frames(); ++k) {
    setPositions(model, ws, m.q.col(k));
    for (std::size_t i = 0; i < landmarks.size(); ++i)
      columns.block<3, 1>(static_cast<Eigen::Index>(3 * i), k) =
          ws.frames[static_cast<std::size_t>(landmarks[i].body)].pointToGlobal(landmarks[i].p_BL_B);
  }
  return tableOfFrames(m.time, labels, columns);
}

}  // namespace girdle::motion
