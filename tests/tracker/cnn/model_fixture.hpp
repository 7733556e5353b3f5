#pragma once
// The model cache written by `make models` (tools/models/fetch-models.sh), as the tests see it:
// the ONNX files and the agreement fixtures (a fixed input and the NumPy reference's outputs of the
// original tfjs graph, tools/models/make_fixture.py). Tests that need the cache GTEST_SKIP when it
// is absent, saying how to make it.
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/core/mat.hpp>

#include "mvskel/tracker/detector/cnn/cnn_backend.hpp"

namespace mvskel::tracker::detector::cnn::test {

inline std::string model_cache_file(const std::string& name) { return default_models_dir() + "/" + name; }

inline bool model_cache_has(const std::string& name) {
  return std::filesystem::is_regular_file(model_cache_file(name));
}

inline std::string missing_model_message(const std::string& name) {
  return "model cache file " + model_cache_file(name) +
         " is absent: run `make models` (or set MVSKEL_MODELS_DIR) to run this test";
}

// <spec>.fixture.{json,bin}: named float32 tensors.
class ModelFixture {
 public:
  explicit ModelFixture(const std::string& spec) {
    const std::string base = model_cache_file(spec + ".fixture");
    std::ifstream index_file(base + ".json");
    index_ = nlohmann::json::parse(index_file);
    std::ifstream bin(base + ".bin", std::ios::binary);
    data_.assign(std::istreambuf_iterator<char>(bin), {});
  }
  // A copy of the tensor as a float32 cv::Mat of the stored shape (NCHW for 4D).
  cv::Mat tensor(const std::string& name) const {
    const auto& t = index_.at("tensors").at(name);
    std::vector<int> shape = t.at("shape").get<std::vector<int>>();
    const size_t offset = t.at("offset_floats").get<size_t>();
    cv::Mat view(static_cast<int>(shape.size()), shape.data(), CV_32F,
                 const_cast<char*>(data_.data()) + offset * sizeof(float));
    return view.clone();
  }

 private:
  nlohmann::json index_;
  std::vector<char> data_;
};

}  // namespace mvskel::tracker::detector::cnn::test
