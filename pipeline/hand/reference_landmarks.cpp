#include "pipeline/hand/reference_landmarks.hpp"

#include <fstream>
#include <sstream>

#include "pipeline/hand/csv_fields.hpp"

namespace ace::hand {

Status parse_reference_landmarks(std::string_view text, std::vector<ReferenceFrame>& out) {
  out.clear();
  std::size_t line_no = 0;
  while (!text.empty()) {
    const std::size_t nl = text.find('\n');
    std::string_view line = text.substr(0, nl);
    text = nl == std::string_view::npos ? std::string_view{} : text.substr(nl + 1);
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.empty()) continue;
    const std::string where = "reference landmarks line " + std::to_string(line_no) + ": ";
    ReferenceFrame f;
    int hand = 0;
    if (!csv::parse_number(csv::next_field(line), f.frame) ||
        f.frame != static_cast<int>(out.size())) {
      return Status::error(where + "expected frame number " + std::to_string(out.size()));
    }
    if (!csv::parse_number(csv::next_field(line), hand) || (hand != 0 && hand != 1)) {
      return Status::error(where + "the hand flag must be 0 or 1");
    }
    f.hand = hand == 1;
    if (f.hand) {
      const std::string_view label = csv::next_field(line);
      if (label == "Left") {
        f.label = HandLabel::kLeft;
      } else if (label == "Right") {
        f.label = HandLabel::kRight;
      } else {
        return Status::error(where + "the label must be Left or Right");
      }
      if (!csv::parse_number(csv::next_field(line), f.label_score) ||
          !csv::parse_points(line, f.image) || !csv::parse_points(line, f.world)) {
        return Status::error(where + "expected a score and 2 x 63 finite numbers");
      }
    }
    if (!line.empty()) return Status::error(where + "unexpected extra fields");
    out.push_back(f);
  }
  return Status::ok();
}

Status load_reference_landmarks(const std::string& path, std::vector<ReferenceFrame>& out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Status::error("cannot open " + path);
  std::ostringstream text;
  text << in.rdbuf();
  return std::move(parse_reference_landmarks(text.str(), out)).context(path);
}

}  // namespace ace::hand
