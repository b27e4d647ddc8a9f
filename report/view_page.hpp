// The 3-D view of a motion as HTML: a section (canvas, time slider, play button, colour choice,
// legend, the geometry as JSON and the script of report/view_script.hpp) for the report of a
// solve, and a page holding that section alone for `girdle view`. Both are self-contained: no
// file or network is fetched when the page is opened.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace girdle::report {

/// <section id="view3d"> for `geometry` (report/view_geometry.hpp), with its style and script.
std::string viewSection(const nlohmann::json& geometry);

/// A whole HTML page with the view alone.
std::string viewPage(const nlohmann::json& geometry);

/// The JSON as the content of a <script> element: "</" written as "<\/" so that no string in
/// the data can close the element.
std::string scriptSafeJson(const nlohmann::json& j);

}  // namespace girdle::report
