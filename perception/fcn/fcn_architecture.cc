#include "tracepick/perception/fcn/fcn_architecture.h"

#include <sstream>
#include <stdexcept>

namespace tracepick::perception {
namespace {

using Kind = FcnLayerSpec::Kind;

FcnLayerSpec Conv(int out, int kernel, int dilation = 1) { return {Kind::kConv, out, kernel, dilation}; }
FcnLayerSpec Pool() { return {Kind::kMaxPool, 0, 0, 1}; }
FcnLayerSpec Up() { return {Kind::kUpsample, 0, 0, 1}; }

std::string LayerText(const FcnLayerSpec& layer) {
  switch (layer.kind) {
    case Kind::kMaxPool:
      return "p";
    case Kind::kUpsample:
      return "u";
    case Kind::kConv:
      break;
  }
  std::string text = "c" + std::to_string(layer.out_channels) + "k" + std::to_string(layer.kernel);
  if (layer.dilation != 1) text += "d" + std::to_string(layer.dilation);
  return text;
}

// Reads the positive integer after `letter` at text[*pos]; throws naming `layer` otherwise.
int ReadNumber(const std::string& layer, char letter, std::size_t* pos) {
  if (*pos >= layer.size() || layer[*pos] != letter) {
    throw std::invalid_argument(std::string("expected '") + letter + "' at position " + std::to_string(*pos));
  }
  ++*pos;
  std::size_t end = *pos;
  while (end < layer.size() && layer[end] >= '0' && layer[end] <= '9') ++end;
  if (end == *pos || end - *pos > 6) {
    throw std::invalid_argument(std::string("expected a number after '") + letter + "'");
  }
  const int value = std::stoi(layer.substr(*pos, end - *pos));
  *pos = end;
  return value;
}

}  // namespace

FcnArchitecture FcnArchitecture::Default() {
  return {{Conv(16, 11), Conv(16, 5), Pool(), Conv(16, 5), Conv(16, 5), Pool(), Conv(32, 5, 2), Conv(32, 5, 4),
           Up(), Conv(16, 3), Up(), Conv(16, 3)}};
}

FcnArchitecture FcnArchitecture::Tiny() {
  return {{Conv(8, 5), Pool(), Conv(8, 3), Pool(), Conv(8, 3, 2), Up(), Conv(8, 3), Up(), Conv(8, 3)}};
}

FcnArchitecture FcnArchitecture::Parse(const std::string& text) {
  FcnArchitecture architecture;
  std::stringstream stream(text);
  std::string layer;
  int index = 0;
  while (std::getline(stream, layer, ',')) {
    // Tolerate spaces around commas.
    const auto first = layer.find_first_not_of(' ');
    const auto last = layer.find_last_not_of(' ');
    layer = first == std::string::npos ? "" : layer.substr(first, last - first + 1);
    try {
      if (layer == "p") {
        architecture.layers.push_back(Pool());
      } else if (layer == "u") {
        architecture.layers.push_back(Up());
      } else {
        std::size_t pos = 0;
        const int out = ReadNumber(layer, 'c', &pos);
        const int kernel = ReadNumber(layer, 'k', &pos);
        int dilation = 1;
        if (pos < layer.size()) dilation = ReadNumber(layer, 'd', &pos);
        if (pos != layer.size()) throw std::invalid_argument("unexpected text after the layer");
        architecture.layers.push_back(Conv(out, kernel, dilation));
      }
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("FCN architecture '" + text + "': layer " + std::to_string(index) + " '" + layer +
                                  "': " + e.what() + " (expected c<out>k<kernel>[d<dilation>], p or u)");
    }
    ++index;
  }
  architecture.Validate();
  return architecture;
}

std::string FcnArchitecture::ToString() const {
  std::string text;
  for (const FcnLayerSpec& layer : layers) text += (text.empty() ? "" : ",") + LayerText(layer);
  return text;
}

void FcnArchitecture::Validate() const {
  const std::string where = "FCN architecture '" + ToString() + "': ";
  if (layers.empty()) throw std::invalid_argument(where + "no layers");
  int open_pools = 0;
  bool has_conv = false;
  for (std::size_t i = 0; i < layers.size(); ++i) {
    const FcnLayerSpec& layer = layers[i];
    const std::string at = where + "layer " + std::to_string(i) + " '" + LayerText(layer) + "': ";
    switch (layer.kind) {
      case Kind::kConv:
        has_conv = true;
        if (layer.out_channels < 1) throw std::invalid_argument(at + "channels must be >= 1");
        if (layer.kernel < 1 || layer.kernel % 2 == 0) throw std::invalid_argument(at + "kernel must be odd and >= 1");
        if (layer.dilation < 1) throw std::invalid_argument(at + "dilation must be >= 1");
        break;
      case Kind::kMaxPool:
        ++open_pools;
        break;
      case Kind::kUpsample:
        if (open_pools == 0) throw std::invalid_argument(at + "upsample without an earlier max pool");
        --open_pools;
        break;
    }
  }
  if (!has_conv) throw std::invalid_argument(where + "no convolution");
  if (layers.back().kind != Kind::kConv) throw std::invalid_argument(where + "the last layer must be a convolution");
  // Unmatched pools would leave the output smaller than the input: every pixel needs a value.
  if (open_pools != 0) {
    throw std::invalid_argument(where + std::to_string(open_pools) +
                                " max pool(s) without a matching upsample (the output must have the input's size)");
  }
}

std::int64_t FcnArchitecture::ParameterCount(int input_channels, int output_channels) const {
  std::int64_t count = 0;
  std::int64_t channels = input_channels;
  for (const FcnLayerSpec& layer : layers) {
    if (layer.kind != Kind::kConv) continue;
    count += channels * layer.out_channels * layer.kernel * layer.kernel + layer.out_channels;
    channels = layer.out_channels;
  }
  return count + channels * output_channels + output_channels;
}

int FcnOutputChannels(FcnTask task) { return task == FcnTask::kSuction ? 1 : 4; }

std::string FcnTaskName(FcnTask task) { return task == FcnTask::kSuction ? "suction" : "grasp"; }

FcnTask ParseFcnTask(const std::string& text) {
  if (text == "suction") return FcnTask::kSuction;
  if (text == "grasp") return FcnTask::kGrasp;
  throw std::invalid_argument("FCN task '" + text + "': expected 'suction' or 'grasp'");
}

std::vector<std::string> FcnChannelNames(FcnTask task) {
  if (task == FcnTask::kSuction) return {"quality"};
  return {"quality", "sin2theta", "cos2theta", "width"};
}

}  // namespace tracepick::perception
