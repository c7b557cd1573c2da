// Case parsing of line_types / lines (io::parse_case) and the errors bad inputs give:
// file:line:key, with the reason and, for names, a suggestion.
#include <gtest/gtest.h>

#include <string>

#include "coral/io/case_model.hpp"
#include "coral/io/yaml_node.hpp"

using namespace coral;

namespace {

std::string make_case(const std::string& type_extra, const std::string& line) {
  return "coral: 1\n"
         "environment: {water_depth: 200, water_density: 1025}\n"
         "bodies:\n"
         "  - {name: spar, mass: 1.0e7, radii_of_gyration: [10, 10, 5]}\n"
         "line_types:\n"
         "  - {name: r4_chain, diameter: 0.146, mass_per_length: 445.8, wet_weight: \"385.3 kgf/m\", ea: 8.05e8"
         + type_extra + "}\n"
         "  - {name: riser_pipe, diameter: 0.5, mass_per_length: 300, ea: 5e9, ei: 1e8, internal_diameter: 0.3,\n"
         "     internal_fluid_density: 800, internal_pressure: \"10 MPa\"}\n"
         "lines:\n" + line;
}

const std::string kGoodLine =
    "  - name: leg1\n"
    "    segments:\n"
    "      - {type: r4_chain, length: 700, elements: 20}\n"
    "    end_a: {anchor: [-600, 0, -200]}\n"
    "    end_b: {body: spar, point: [0, 0, -10]}\n"
    "    seabed: {stiffness: 1.0e5, friction: 0.3}\n"
    "    outputs: {tension_at: [0, 0.5, 1]}\n"
    "    attachments: [{at: 350, mass: 2000, volume: 0.5}, {at: \"25 %\", net_force: -1e4}]\n";

/// Expects parse_case to throw an InputError whose text contains every fragment.
void expect_error(const std::string& text, std::initializer_list<std::string> fragments) {
  try {
    io::parse_case(io::CaseNode::load_string(text, "case.yaml"));
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    for (const auto& f : fragments) EXPECT_NE(msg.find(f), std::string::npos) << "missing '" << f << "' in: " << msg;
  }
}

}  // namespace

TEST(LinesInputs, ValidCaseParses) {
  const io::Case c = io::parse_case(io::CaseNode::load_string(make_case("", kGoodLine), "case.yaml"));
  ASSERT_EQ(c.line_types.size(), 2u);
  ASSERT_EQ(c.lines.size(), 1u);
  const auto& t = c.line_types[0];
  EXPECT_NEAR(t.wet_weight, 385.3 * 9.80665, 1e-9 * t.wet_weight);
  // displaced area from the wet weight: (m g − w) / (ρ g)
  EXPECT_NEAR(t.displaced_area, (445.8 - 385.3) / 1025.0, 1e-12);
  EXPECT_NEAR(c.line_types[1].internal_pressure, 1e7, 1e-3);
  const auto& l = c.lines[0];
  EXPECT_EQ(l.end_a.kind, io::LineEndSpec::Kind::kAnchor);
  EXPECT_EQ(l.end_b.kind, io::LineEndSpec::Kind::kBody);
  EXPECT_EQ(l.end_b.body, "spar");
  EXPECT_EQ(l.segments[0].type_index, 0);
  EXPECT_NEAR(l.seabed.friction, 0.3, 1e-15);
  ASSERT_EQ(l.attachments.size(), 2u);
  EXPECT_NEAR(l.attachments[1].arc_length(700.0), 175.0, 1e-12);
  EXPECT_TRUE(c.unparsed_sections.empty());
}

TEST(LinesInputs, MidWaterAndPileTopEndsAreValid) {
  const std::string line =
      "  - name: jumper\n"
      "    segments: [{type: riser_pipe, length: 300, elements: 10}]\n"
      "    end_a: {anchor: [-200, 0, -150]}\n"   // 50 m above the seabed
      "    end_b: {fixed: [0, 0, -20], direction: [0, 0, 1]}\n";
  const io::Case c = io::parse_case(io::CaseNode::load_string(make_case("", line), "case.yaml"));
  ASSERT_EQ(c.lines.size(), 1u);
  EXPECT_TRUE(c.lines[0].end_b.direction.has_value());
}

TEST(LinesInputs, NegativeEaIsRejectedWithLocation) {
  std::string text = make_case("", kGoodLine);
  text.replace(text.find("ea: 8.05e8"), 10, "ea: -1.2e9");
  expect_error(text, {"case.yaml:6", "line_types[0].ea", "must be > 0", "-1.2e+09"});
}

TEST(LinesInputs, UnknownLineTypeSuggestsTheClosest) {
  std::string line = kGoodLine;
  line.replace(line.find("type: r4_chain"), 14, "type: r4_chian");
  expect_error(make_case("", line), {"case.yaml:12", "lines[0].segments[0].type", "unknown line type 'r4_chian'",
                                     "did you mean 'r4_chain'"});
}

TEST(LinesInputs, AnchorBelowTheSeabedIsRejected) {
  std::string line = kGoodLine;
  line.replace(line.find("[-600, 0, -200]"), 15, "[-600, 0, -230]");
  expect_error(make_case("", line), {"case.yaml:13", "lines[0].end_a", "30 m below the seabed"});
}

TEST(LinesInputs, SegmentLengthMustBePositive) {
  std::string line = kGoodLine;
  line.replace(line.find("length: 700"), 11, "length: 0");
  expect_error(make_case("", line), {"lines[0].segments[0].length", "must be > 0"});
}

TEST(LinesInputs, UnknownBodySuggestsTheClosest) {
  std::string line = kGoodLine;
  line.replace(line.find("body: spar"), 10, "body: sparr");
  expect_error(make_case("", line), {"lines[0].end_b.body", "no body named 'sparr'", "did you mean 'spar'"});
}

TEST(LinesInputs, UnknownKeySuggestsTheClosest) {
  std::string line = kGoodLine;
  line.replace(line.find("seabed: {stiffness"), 18, "seabed: {stifness");
  expect_error(make_case("", line), {"lines[0].seabed", "stifness"});
}
