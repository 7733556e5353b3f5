#pragma once
// Reading the YAML files OpenCV's FileStorage writes (rig files, iai_kinect2 calibrations) with
// the project's strict YAML reader (core/yaml/reader.hpp), not with FileStorage itself. OpenCV's
// parser is not made for files a user may have broken: on some malformed files it never returns
// (a 20-byte one found by fuzz/rig_file_fuzz.cpp), on others it computes negative lengths, and
// its errors carry no line. The strict reader stops on every such file with file:line:col.
// FileStorage still writes these files, so what mvskel writes is OpenCV's own format.
#include <filesystem>
#include <string>

#include <Eigen/Core>

#include "mvskel/core/yaml/reader.hpp"

namespace mvskel::core::io {

// The calibration matrices are at most 4x4 and distortion vectors at most 1x14 (OpenCV's longest
// model): a side beyond this is not a calibration.
inline constexpr int kMaxOpenCvMatrixSide = 16;

// Parses `text` (the contents of `file`) as one FileStorage YAML document whose root is a
// mapping. The "%YAML:1.0" first line FileStorage writes (its spelling of the YAML directive,
// which YAML parsers refuse) is read as a comment. A syntax error or a root that is not a mapping
// is an InputError at file:line:col.
yaml::Value parse_opencv_yaml(const std::string& text, const std::string& file);
// Reads `file` and parses it as parse_opencv_yaml does; an unreadable file is an InputError naming it.
yaml::Value load_opencv_yaml(const std::filesystem::path& file);

// The matrix an `!!opencv-matrix` mapping holds (rows, cols, dt, data; the tag itself optional),
// as doubles. rows and cols must be integers in [1, kMaxOpenCvMatrixSide], dt one of OpenCV's
// single-channel element types (u c w s i f d), data exactly rows x cols finite numbers in
// row-major order; anything else is an InputError at the offending value.
Eigen::MatrixXd opencv_matrix(const yaml::Value& value);

}  // namespace mvskel::core::io
