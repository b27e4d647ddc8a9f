#include "report/view_page.hpp"

#include <sstream>

#include "report/svg_plot.hpp"
#include "report/view_script.hpp"

namespace girdle::report {

namespace {

const char* kViewStyle = R"(
#view3d canvas { width: 100%; max-width: 1100px; height: 640px; display: block; border: 1px solid #ccc; cursor: grab; touch-action: none; }
#view3d .view-controls { display: flex; align-items: center; gap: 10px; margin: 6px 0; font-size: 13px; max-width: 1100px; }
#view3d .view-slider { flex: 1; }
#view3d .view-frame { min-width: 330px; font-variant-numeric: tabular-nums; }
#view3d .view-legend { font-size: 12px; color: #444; max-width: 1100px; }
#view3d .view-hover { min-height: 16px; font-size: 13px; color: #222; }
#view3d .view-ramp { display: inline-block; width: 140px; height: 10px; vertical-align: middle; border: 1px solid #999;
  background: linear-gradient(to right, #d8b4ae 0%, #e9b44c 35%, #e0592a 70%, #9e0f0f 100%); }
)";

}  // namespace

std::string scriptSafeJson(const nlohmann::json& j) {
  const std::string s = j.dump();
  std::string out;
  out.reserve(s.size() + 16);
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '<' && i + 1 < s.size() && s[i + 1] == '/')
      out += "<\\";
    else
      out += s[i];
  }
  return out;
}

std::string viewSection(const nlohmann::json& g) {
  const bool activation = g.contains("activation"), force = g.contains("force"), gh = g.contains("gh");
  std::ostringstream h;
  h << "<style>" << kViewStyle << "</style>\n<section id=\"view3d\"><h2>3-D view of the motion</h2>\n";
  if (g.contains("title") && !g["title"].get<std::string>().empty())
    h << "<p class=\"note\">" << escapeXml(g["title"].get<std::string>()) << "</p>\n";
  h << "<canvas width=\"1100\" height=\"640\" aria-label=\"3-D view of the model\"></canvas>\n"
    << "<div class=\"view-controls\"><button type=\"button\" class=\"view-play\">Play</button>"
    << "<input type=\"range\" class=\"view-slider\" min=\"0\" max=\"0\" value=\"0\" step=\"1\" aria-label=\"frame\">"
    << "<span class=\"view-frame\"></span>";
  if (activation || force) {
    h << "<label>colour by <select class=\"view-colour\">";
    if (activation) h << "<option value=\"activation\">activation</option>";
    if (force) h << "<option value=\"force\">force</option>";
    h << "<option value=\"none\">nothing</option></select></label>";
  }
  h << "</div>\n<div class=\"view-legend view-hover\" aria-live=\"polite\"></div>\n"
    << "<p class=\"view-legend view-note\">Drag to rotate, wheel to zoom, slider or Play to move in time; the pointer "
    << "over a muscle names it. "
    << "Bones (brown) join the model's landmarks (or, without landmarks, its joint centres); "
    << (g.contains("ellipsoids") && !g["ellipsoids"].empty() ? "the rib-cage ellipsoid is the grey wireframe; " : "")
    << "every muscle segment is drawn through its via points and over its wrapping surfaces. ";
  if (activation || force)
    h << "Muscle colour: <span class=\"view-ramp\"></span> <span class=\"view-ramp-max\"></span>. ";
  else
    h << "Muscles are drawn in one colour (a motion without a solve). ";
  if (g.contains("glenoid"))
    h << "Green polygon on the glenoid: the directional limits of the GH shear/compression ratio (Lippitt &amp; "
         "Matsen), "
         "drawn one humeral-head radius from the head centre, so that a force line through the head centre that "
         "meets the glenoid inside it is stable. ";
  if (gh && !g.contains("glenoid"))
    h << "Purple arrow: the humerus's force on the scapula, ending at the GH joint centre, its length proportional "
         "to the force (the longest arrow is the largest GH force of the motion).";
  else if (gh)
    h << "Purple arrow: the humerus's force on the glenoid, along its line through the head centre, ending where "
         "it meets the glenoid plane (green dot inside the polygon, red outside); its length is proportional to the "
         "force (the longest arrow is the largest GH force of the motion).";
  h << "</p>\n<script type=\"application/json\" id=\"girdle-view-data\">" << scriptSafeJson(g) << "</script>\n"
    << "<script>" << viewScript() << "</script>\n</section>\n";
  return h.str();
}

std::string viewPage(const nlohmann::json& g) {
  std::ostringstream h;
  const std::string title = g.contains("title") ? g["title"].get<std::string>() : std::string("girdle view");
  h << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>girdle view: " << escapeXml(title)
    << "</title>\n<style>body { font-family: \"DejaVu Sans\", Arial, sans-serif; margin: 16px 24px; color: #222; }\n"
    << "h2 { font-size: 17px; } p.note { font-size: 13px; color: #444; }</style>\n</head>\n<body>\n"
    << viewSection(g) << "</body>\n</html>\n";
  return h.str();
}

}  // namespace girdle::report
