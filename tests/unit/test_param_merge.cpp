// merge_params: grow's parameters from defaults, the state's stored values
// and the options given, against hand-written expectations.
#include <gtest/gtest.h>

#include <string>

#include "core/error.hpp"
#include "model/param_merge.hpp"

using namespace foldkit;

namespace {
// The message of the exception E thrown by merge_params(in), or "" when none.
template <class E>
std::string refusal(const ParamMergeInput& in) {
  try {
    merge_params(in);
  } catch (const E& e) {
    return e.what();
  }
  return "";
}
bool usage_error(const ParamMergeInput& in) {
  try {
    merge_params(in);
  } catch (const UsageError&) {
    return true;
  } catch (const Error&) {
  }
  return false;
}
}  // namespace

TEST(ParamMerge, FirstSegmentTakesTheOptionValues) {
  ParamMergeInput in;
  in.stored = nullptr;
  in.values.bulk = 7;                  // given
  in.values.thickness_initial = 0.05;  // given
  in.values.contact = false;           // --no-contact
  in.values.bll_model = BllModel::Tallinen;
  in.given.bulk = in.given.thickness_initial = in.given.contact = in.given.bll_model = true;
  const ParamMerge r = merge_params(in);
  EXPECT_TRUE(r.changes.empty());
  EXPECT_EQ(r.params.bulk, 7.0);
  EXPECT_EQ(r.params.thickness_initial, 0.05);
  EXPECT_FALSE(r.params.contact);
  EXPECT_EQ(r.params.bll_model, BllModel::Tallinen);
  EXPECT_EQ(r.params.mu_grey, 1.0);  // default
}

TEST(ParamMerge, StoredValuesWinOverOptionsNotGiven) {
  ModelParams stored;
  stored.bulk = 6;
  stored.contact = false;
  ParamMergeInput in;
  in.stored = &stored;
  in.values.bulk = 5;  // the option's default, not given
  const ParamMerge r = merge_params(in);
  EXPECT_TRUE(r.changes.empty());
  EXPECT_EQ(r.params.bulk, 6.0);
  EXPECT_FALSE(r.params.contact);
}

TEST(ParamMerge, GivenSameAsStoredIsNoChange) {
  ModelParams stored;
  ParamMergeInput in;
  in.stored = &stored;
  in.given.bulk = in.given.thickness_initial = true;  // equal to the stored defaults
  EXPECT_TRUE(merge_params(in).changes.empty());
}

TEST(ParamMerge, DifferingGivenValuesAreRefusedNamingThem) {
  ModelParams stored;  // Hi 2.48 mm, bulk 5
  ParamMergeInput in;
  in.stored = &stored;
  in.source = "s22.vtu";
  in.values.bulk = 7;
  in.values.thickness_initial = 1.98 / 59.0;
  in.given.bulk = in.given.thickness_initial = true;
  EXPECT_FALSE(usage_error(in));  // exit 1, not 2
  EXPECT_EQ(refusal<Error>(in),
            "parameters differ from those stored in 's22.vtu' (set by its first grow segment): "
            "--thickness-mm 1.98 mm (state: 2.48 mm); --bulk 7 (state: 5); pass "
            "--override-params to change them mid-run");
}

TEST(ParamMerge, OverrideAppliesAndListsTheChanges) {
  ModelParams stored;
  ParamMergeInput in;
  in.stored = &stored;
  in.override_params = true;
  in.values.damping = 0.25;
  in.values.contact = false;
  in.values.bll_model = BllModel::Tallinen;
  in.given.damping = in.given.contact = in.given.bll_model = true;
  const ParamMerge r = merge_params(in);
  ASSERT_EQ(r.changes.size(), 3u);
  EXPECT_EQ(r.changes[0], "--damping 0.25 (state: 0.5)");
  EXPECT_EQ(r.changes[1], "--no-contact (state: contact on)");
  EXPECT_EQ(r.changes[2], "--bll-model tallinen (state: wang)");
  EXPECT_EQ(join_changes(r.changes),
            "--damping 0.25 (state: 0.5); --no-contact (state: contact on); --bll-model "
            "tallinen (state: wang)");
  EXPECT_EQ(r.params.damping, 0.25);
  EXPECT_FALSE(r.params.contact);
  EXPECT_EQ(r.params.bll_model, BllModel::Tallinen);
  EXPECT_EQ(r.params.bulk, 5.0);
}

TEST(ParamMerge, OutOfRangeValuesNameTheOptionAndValue) {
  ParamMergeInput in;
  in.stored = nullptr;
  in.values.mu_grey = -1;
  in.given.mu_grey = true;
  EXPECT_TRUE(usage_error(in));
  EXPECT_EQ(refusal<UsageError>(in), "--mu-grey -1: must be positive and finite");
  in.values.mu_grey = 1;
  in.values.thickness_initial = -2.0 / 59.0;
  EXPECT_EQ(refusal<UsageError>(in), "--thickness-mm -2: must be positive and finite");
  in.values.thickness_initial = 0.04;
  in.values.dt_scale = 0;
  EXPECT_EQ(refusal<UsageError>(in), "--dt-scale 0: must be positive and finite");
  in.values.dt_scale = 1;
  in.values.damping = -0.5;
  EXPECT_EQ(refusal<UsageError>(in), "--damping -0.5: must be >= 0");
  in.values.damping = 0;  // allowed
  in.values.thickening = -0.3 / 59.0;
  EXPECT_EQ(refusal<UsageError>(in), "--thickening-mm -0.3: must be >= 0");
  in.values.thickening = 0;
  EXPECT_NO_THROW(merge_params(in));
}

TEST(ParamMerge, OutOfRangeStoredValueSaysWhereItCameFrom) {
  ModelParams stored;
  stored.bulk = -3;
  ParamMergeInput in;
  in.stored = &stored;
  in.source = "s.vtu";
  EXPECT_EQ(refusal<UsageError>(in), "--bulk -3: must be positive and finite (stored in 's.vtu')");
}

TEST(ParamMerge, ContactDistanceIsFixedByTheFirstSegment) {
  // mm on the command line, model units stored; 0 (0.2 a) allowed; a later
  // segment with another value is refused naming it, in mm.
  ModelParams stored;
  stored.contact_distance = 0.12 / 59.0;
  ParamMergeInput in;
  in.stored = &stored;
  in.source = "s29.vtu";
  in.values.contact_distance = 0.0;
  in.given.contact_distance = true;
  EXPECT_EQ(refusal<Error>(in),
            "parameters differ from those stored in 's29.vtu' (set by its first grow segment): "
            "--contact-distance-mm 0 mm (state: 0.12 mm); pass --override-params to change them "
            "mid-run");
  in.stored = nullptr;
  EXPECT_EQ(merge_params(in).params.contact_distance, 0.0);
  in.values.contact_distance = -0.1 / 59.0;
  EXPECT_EQ(refusal<UsageError>(in), "--contact-distance-mm -0.1: must be >= 0");
}
