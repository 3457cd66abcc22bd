// The case's "diagnosis": the kinds of element whose effects and corrections cvs diagnose
// considers.
#include "tests/pipeline/case/case_loader_test_support.hpp"

namespace cvs::case_test {
namespace {

TEST_F(CaseLoaderTest, DiagnosisTargetsAreReadAndCheckedAgainstTheElementKinds) {
  json text = json::parse(pendulum_case);
  EXPECT_TRUE(load_case(write("all.json", text)).diagnosis_targets.empty()) << "no section: every kind";
  text["diagnosis"] = {{"targets", {"belt", "contact", "record"}}, {"notes", "why"}};
  EXPECT_EQ(load_case(write("scoped.json", text)).diagnosis_targets, (std::vector<std::string>{"belt", "contact", "record"}));
  text["diagnosis"] = {{"targets", {"belt", "belts"}}};
  const std::string error = error_of(write("case.json", text));
  EXPECT_NE(error.find("/diagnosis/targets/1"), std::string::npos) << error;
  EXPECT_NE(error.find("expected one of: contact, joint, segment, accelerometer, airbag, belt, airbag_contact, record"), std::string::npos) << error;
  text["diagnosis"] = {{"targets", {"belt"}}, {"depth", 2}};
  EXPECT_NE(error_of(write("case.json", text)).find("/diagnosis/depth"), std::string::npos);
}

} // namespace
} // namespace cvs::case_test
