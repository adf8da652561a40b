// Pictures of one frame for people (host only, through libpng): the frame 4x
// with what `turf lines`, `turf robots` or `turf landmarks` found drawn over it.
#ifndef TURF_EVAL_PICTURES_HPP
#define TURF_EVAL_PICTURES_HPP

#include <string>

#include "eval/frame_reports.hpp"

namespace turf {
namespace eval {

// Points (left cyan, right magenta) and segments (lines red, walls blue,
// unknown yellow).
bool write_lines_picture(const std::string& path, const Frame& frame, const LinesReport& r, std::string* error);
// Each robot's centre (white), start line (yellow), searches (green: found
// dark green, grey: reached the border) and foot (red: found, orange: the
// robot is nearer than this).
bool write_robots_picture(const std::string& path, const Frame& frame, const RobotsReport& r, std::string* error);
// The frame in colour with each blob's bounding box in its colour, each
// sighting's axis from T to B (white when usable, black with a red cross at
// M when not) and its name as a flag right of it (the top band's colour over
// the bottom's).
bool write_landmarks_picture(const std::string& path, const Frame& frame, const LandmarksReport& r,
                             std::string* error);

}  // namespace eval
}  // namespace turf

#endif  // TURF_EVAL_PICTURES_HPP
