// The parameters panel's model: every value goes through validate(); invalid values are reported
// by field and never applied; edits say when they take effect.
#include <gtest/gtest.h>

#include "params.h"

using namespace clogbox;
using namespace clogbox::viewer;

TEST(Params, ValidDraftIsApplicable) {
  ParamEditor editor{Config{}};
  EXPECT_TRUE(editor.valid());
  ASSERT_TRUE(editor.applicable().has_value());
  EXPECT_EQ(editor.applicable()->aperture, Config{}.aperture);
  EXPECT_FALSE(editor.error_for("aperture"));
}

TEST(Params, InvalidValueShowsTheReasonAndIsNeverApplied) {
  ParamEditor editor{Config{}};
  editor.draft().aperture = 19.5;  // wider than the 20 d silo allows
  EXPECT_FALSE(editor.valid());
  EXPECT_FALSE(editor.applicable().has_value());
  const auto reason = editor.error_for("aperture");
  ASSERT_TRUE(reason.has_value());
  EXPECT_NE(reason->find("19.5"), std::string::npos) << *reason;
  EXPECT_NE(reason->find("too wide"), std::string::npos) << *reason;
  // Other fields stay clean.
  EXPECT_FALSE(editor.error_for("friction"));
}

TEST(Params, SeveralErrorsOfOneFieldAreJoined) {
  ParamEditor editor{Config{}};
  editor.draft().restitution = 2;
  editor.draft().velocity_iterations = 0;
  EXPECT_TRUE(editor.error_for("restitution"));
  EXPECT_TRUE(editor.error_for("velocity-iterations"));
  EXPECT_EQ(editor.errors().size(), 2u);
}

TEST(Params, ApertureAndTimeoutTakeEffectOnTheNextOpen) {
  const Config running;
  ParamEditor editor{running};
  editor.draft().aperture = 4;
  editor.draft().clog_timeout = 2;
  EXPECT_EQ(editor.pending(running), (std::vector<std::string>{"aperture", "clog-timeout"}));
  EXPECT_FALSE(editor.needs_new_fill(running));
  const std::string note = editor.pending_note(running);
  EXPECT_NE(note.find("next Open"), std::string::npos) << note;
  EXPECT_EQ(note.find("New fill"), std::string::npos) << note;
}

TEST(Params, PackingValuesNeedANewFill) {
  const Config running;
  ParamEditor editor{running};
  EXPECT_TRUE(editor.pending_note(running).empty());
  for (auto edit : std::vector<void (*)(Config&)>{
           [](Config& c) { c.shape = Shape::kPentagon; }, [](Config& c) { c.friction = 0.3; },
           [](Config& c) { c.grains = 500; }, [](Config& c) { c.seed = 99; },
           [](Config& c) { c.dt_factor = 0.01; },
           [](Config& c) { c.criterion = SizeCriterion::kPerimeter; }}) {
    editor.draft() = running;
    edit(editor.draft());
    EXPECT_TRUE(editor.needs_new_fill(running));
    EXPECT_NE(editor.pending_note(running).find("New fill"), std::string::npos);
  }
}

TEST(Params, EveryPanelFieldIsAValidateField) {
  // The panel marks errors by validate()'s field names: a typo would hide an error.
  Config bad;
  bad.aperture = -1;
  bad.friction = -1;
  bad.restitution = -1;
  bad.grains = 0;
  bad.width = 0;
  bad.height = 0;
  bad.clog_timeout = -1;
  bad.grain_size = -1;
  bad.dt_factor = -1;
  bad.velocity_iterations = 0;
  bad.position_iterations = 0;
  ParamEditor editor{bad};
  for (const char* f :
       {"aperture", "friction", "restitution", "grains", "width", "height", "clog-timeout",
        "grain-size", "dt-factor", "velocity-iterations", "position-iterations"}) {
    EXPECT_TRUE(editor.error_for(f)) << f;
    bool listed = false;
    for (const auto& p : panel_fields()) listed = listed || std::string(p.field) == f;
    EXPECT_TRUE(listed) << f;
  }
}
