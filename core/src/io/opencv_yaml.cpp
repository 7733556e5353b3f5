#include "io/opencv_yaml.hpp"

#include <string_view>

#include "mvskel/core/io/read_file.hpp"

namespace mvskel::core::io {

yaml::Value parse_opencv_yaml(const std::string& text, const std::string& file) {
  std::string yaml_text = text;
  // "%YAML:1.0" -> "#YAML:1.0": same length, so every later line and column stays where it was.
  if (std::string_view(yaml_text).substr(0, 6) == "%YAML:") yaml_text[0] = '#';
  const yaml::Value root(yaml::parse_document(yaml_text, file), file, "");
  root.expect_map();
  return root;
}

yaml::Value load_opencv_yaml(const std::filesystem::path& file) {
  const std::optional<std::string> text = read_file(file);
  if (!text) throw InputError({file.string()}, "cannot open the file (does it exist and is it readable?)");
  return parse_opencv_yaml(*text, file.string());
}

Eigen::MatrixXd opencv_matrix(const yaml::Value& value) {
  if (!value.is_map()) value.fail("expected an OpenCV matrix (!!opencv-matrix with rows, cols, dt, data)");
  yaml::MapReader r = value.as_map({"rows", "cols", "dt", "data"});
  const auto rows = r.get("rows", "the matrix's row count").as_integer(1, kMaxOpenCvMatrixSide);
  const auto cols = r.get("cols", "the matrix's column count").as_integer(1, kMaxOpenCvMatrixSide);
  // OpenCV's element-type letters (cv::FileStorage, persistence.cpp: symbolToType).
  r.get("dt", "the element type").as_choice({"u", "c", "w", "s", "i", "f", "d"}, "element type");
  const std::vector<double> data =
      r.get("data", "the elements, row by row").as_numbers(static_cast<std::size_t>(rows * cols));
  return Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(data.data(), rows, cols);
}

}  // namespace mvskel::core::io
