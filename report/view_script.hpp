// The JavaScript of the 3-D view (report/view_page.hpp): plain WebGL 1, no library, so that a
// page stays one small file that works offline. It reads the geometry (report/view_geometry.hpp)
// from <script type="application/json" id="girdle-view-data"> and drives the elements of the
// view section (canvas, slider, play button, colour choice).
//
// Drawing: every line (bone outline, muscle path, ellipsoid wireframe, stability polygon, GH
// arrow) is a screen-space quad of a fixed pixel width (WebGL line widths above 1 px are not
// supported by most drivers), with a round point at each vertex to close the joins; depth test on.
// Page hooks: #frame=K in the address opens frame K; #view=AZ,EL,ZOOM and #focus=gh set the
// camera; #selftest renders frame 0, moves the slider to the middle frame, presses Play and
// advances its clock by 1 s, and writes {"rendered": non-background pixels, "changed": pixels
// that differ between the two frames, "frame": the frame the slider showed, "played": frames
// advanced by Play, "hover": the segment named with the pointer on the middle of segment 0's
// path} to data-selftest of the section and to the console
// (tests/report/run_browser_test.sh reads it).
#pragma once

namespace girdle::report {

/// The script's source text.
const char* viewScript();

}  // namespace girdle::report
