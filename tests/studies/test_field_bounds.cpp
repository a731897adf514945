// SPDX-License-Identifier: BSD-3-Clause
// Every admissible interval a field table declares (Bounds, studies/fields.hpp: what the FMUs'
// modelDescription.xml and the Python docstrings show) against the owner's own configuration
// check (validate() / configure(), the ConfigError rules of the core): a value at or just inside
// each end is accepted, a value just outside is refused naming the field (and element), NaN is
// refused, and the preset lies inside. So the declared ranges and the checks cannot drift apart.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "nanfsmc/presets/paper.hpp"
#include "nanfsmc/presets/paper_benchmarks.hpp"
#include "nanfsmc/studies/params.hpp"

using namespace nanfsmc;
using namespace nanfsmc::studies;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

/// A value just inside an open finite end (well inside: products of the value with the preset's
/// other fields stay representable).
double nudge_in(double end, double towards) { return end + (towards > end ? 1 : -1) * std::fmax(1e-3, std::fabs(end) * 1e-3); }

template <typename P, typename Check>
void expect_bounds_agree(const FieldTable<P>& table, const P& preset, Check check) {
  int declared = 0;
  for (const auto& f : table.fields()) {
    if (f.kind != FieldKind::real && f.kind != FieldKind::array) continue;
    const Bounds& b = f.bounds;
    ASSERT_TRUE(b.declared) << table.owner() << "." << f.name << ": a real field without a declared range";
    ++declared;
    for (int i = 0; i < f.size; ++i) {
      const std::string key = f.size > 1 ? f.name + "[" + std::to_string(i) + "]" : f.name;
      const std::string where = table.owner() + "." + key + " in " + b.text();
      auto with = [&](double x) {
        P p = preset;
        EXPECT_EQ(f.set(p, i, Value(x)), "") << where;
        return check(p);
      };
      auto accepted = [&](double x) {
        const ConfigError e = with(x);
        EXPECT_TRUE(e.ok()) << where << ": " << x << " is inside but refused: " << e.message();
      };
      auto refused = [&](double x) {
        const ConfigError e = with(x);
        EXPECT_TRUE(names_field(e, f.name) && (f.size == 1 || e.index == i))
            << where << ": " << x << " is outside but " << (e.ok() ? std::string("accepted") : "refused as " + e.message());
      };
      const double start = f.get(preset, i).number;
      EXPECT_TRUE(b.contains(start)) << where << ": the preset " << start << " is outside";
      // In a strictly increasing array an element lies between its neighbours too: there the
      // ends of the interval are checked on the first element, the order on the others.
      const bool ordered_inner = b.increasing && i > 0;
      if (ordered_inner) {
        const double prev = f.get(preset, i - 1).number;
        const double next = i + 1 < f.size ? f.get(preset, i + 1).number : prev + 2 * std::fabs(prev) + 1;
        accepted(0.5 * (prev + next));
        refused(prev);
      }
      if (std::isfinite(b.lo)) {
        if (!ordered_inner) accepted(b.lo_open ? nudge_in(b.lo, b.hi) : b.lo);
        refused(b.lo_open ? b.lo : std::nextafter(b.lo, -kInf));
      } else {
        if (b.lo_open) refused(-kInf);
        else accepted(-kInf);
      }
      if (std::isfinite(b.hi)) {
        accepted(b.hi_open ? nudge_in(b.hi, b.lo) : b.hi);
        refused(b.hi_open ? b.hi : std::nextafter(b.hi, kInf));
      } else {
        if (b.hi_open) refused(kInf);
        else if (!b.increasing || i + 1 == f.size) accepted(kInf);
      }
      refused(std::numeric_limits<double>::quiet_NaN());
    }
  }
  EXPECT_GT(declared, 0) << table.owner();
}

template <typename C>
ConfigError configure_check(const typename C::Params& p) {
  C c;
  return c.configure(p);
}
}  // namespace

TEST(FieldBounds, NanfsmcParametersAgreeWithConfigure) {
  using C = paper::NanfsmcController<double>;
  expect_bounds_agree(adaptive_fields<C>(), paper::nanfsmc<double>(), configure_check<C>);
}

TEST(FieldBounds, AnsmcParametersAgreeWithConfigure) {
  using C = paper::AnsmcController<double>;
  expect_bounds_agree(adaptive_fields<C>(), paper::ansmc<double>(), configure_check<C>);
}

TEST(FieldBounds, PidParametersAgreeWithConfigure) {
  for (int case_no : {1, 2}) expect_bounds_agree(pid_fields(), paper::pid<double>(case_no), configure_check<Pid<double>>);
}

TEST(FieldBounds, PlantParametersAgreeWithValidate) {
  expect_bounds_agree(coupled_tank_fields(), CoupledTank<double>::Params{}, CoupledTank<double>::validate);
  expect_bounds_agree(quadruple_tank_fields(), QuadrupleTank<double>::Params{}, QuadrupleTank<double>::validate);
  expect_bounds_agree(dc_motor_arm_fields(), DcMotorArm<double>::Params{}, DcMotorArm<double>::validate);
}

TEST(FieldBounds, RigParametersAgreeWithValidate) {
  expect_bounds_agree(rig_fields(), paper::rig<double>(), RigConfig<double>::validate);
}

TEST(FieldBounds, TextIsIntervalNotation) {
  EXPECT_EQ(Bounds::positive().text(), "(0, inf)");
  EXPECT_EQ(Bounds::non_negative().text(), "[0, inf)");
  EXPECT_EQ(Bounds::of(0, true, 1, false).text(), "(0, 1]");
  EXPECT_EQ(Bounds::of(0, true, kInf, false).text(), "(0, inf]");
  EXPECT_EQ(Bounds::not_nan().text(), "[-inf, inf]");
  EXPECT_EQ(Bounds{}.text(), "");
  EXPECT_TRUE(Bounds::positive().contains(1e-300));
  EXPECT_FALSE(Bounds::positive().contains(0));
  EXPECT_FALSE(Bounds::not_nan().contains(std::nan("")));
  EXPECT_TRUE(Bounds::not_nan().contains(-kInf));
}
