// The page's side of the bridge (services/bridge_web): what the browsers get (a snapshot, then
// numbered updates, none for a repeat), the figures in the bridge's units, and the commands a
// page may send (BAM: a caution is neither acknowledged nor silenced).
#include <google/protobuf/struct.pb.h>
#include <google/protobuf/util/json_util.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "sas/bridge_web/bridge_page.h"
#include "sas/core/units.h"

namespace sas::bridge_web {
namespace {

namespace pb = google::protobuf;
namespace ra = sas::roll_advisor;
using bridge_display::ReceivedMessage;

constexpr TimeNs kEpoch = 1'797'163'200'000'000'000LL;  // 2026-12-13 12:00:00 UTC

pb::Struct parsed(const std::string& json) {
  pb::Struct object;
  EXPECT_TRUE(pb::util::JsonStringToMessage(json, &object).ok()) << json;
  return object;
}

double number(const pb::Struct& object, const std::string& key) {
  return object.fields().at(key).number_value();
}

const pb::Struct& child(const pb::Struct& object, const std::string& key) {
  return object.fields().at(key).struct_value();
}

ra::Alert roll_alert(std::uint32_t revision, ra::AlertState state, ra::AlertPriority priority) {
  ra::Alert alert;
  alert.id = 3001;
  alert.instance = 1;
  alert.revision = revision;
  alert.state = state;
  alert.priority = priority;
  alert.last_change_ns = kEpoch + 65'000'000'000LL;
  alert.stamp_ns = alert.last_change_ns;
  alert.text = "Parametric roll p95 31 deg";
  return alert;
}

ra::RollRisk head_sea_risk(std::uint64_t evaluation_id, TimeNs stamp_ns) {
  ra::RollRisk risk;
  risk.stamp_ns = stamp_ns;
  risk.evaluation_id = evaluation_id;
  risk.condition.heading_rad = sas::deg_to_rad(-1.4);  // 358.6 deg true
  risk.condition.speed_m_s = sas::kn_to_m_s(5.6);
  risk.condition.gm_m = 1.93;
  risk.condition.hs_m = 8.0;
  risk.condition.tp_s = 13.0;
  risk.condition.encounter_period_s = std::nan("");
  risk.horizon_s = 600.0;
  risk.expected_max_roll_rad = sas::deg_to_rad(22.0);
  risk.p95_max_roll_rad = sas::deg_to_rad(31.0);
  risk.exceedance = {{sas::deg_to_rad(25.0), 0.25}};
  risk.time_to_onset_s = 240.0;
  risk.ensemble_size = 16;
  risk.advice = ra::AdviceStatus::kAdvised;
  risk.recommendation =
      ra::Recommendation{sas::deg_to_rad(90.0), sas::kn_to_m_s(5.6), sas::deg_to_rad(7.4)};
  return risk;
}

ReceivedMessage received(bridge_display::OutputMessage message, TimeNs arrival_ns) {
  return ReceivedMessage{std::move(message), arrival_ns};
}

TEST(BridgePage, RiskInTheBridgesUnitsNumberedFromOne) {
  BridgePage page;
  const auto update = page.apply(received(head_sea_risk(7, kEpoch), kEpoch + 2'000'000));
  ASSERT_TRUE(update);
  const pb::Struct json = parsed(*update);
  EXPECT_EQ(json.fields().at("kind").string_value(), "risk");
  EXPECT_EQ(number(json, "seq"), 1.0);
  const pb::Struct& risk = child(json, "risk");
  // Conversions at the interface: degrees within 1e-9 (rounding of the radians only), knots
  // from m/s by 1852/3600 exactly, a negative heading wrapped to 0..360, NaN as null.
  EXPECT_NEAR(number(risk, "heading_deg"), 358.6, 1e-9);
  EXPECT_NEAR(number(risk, "speed_kn"), 5.6, 1e-12);
  EXPECT_NEAR(number(risk, "p95_max_roll_deg"), 31.0, 1e-9);
  EXPECT_EQ(risk.fields().at("encounter_period_s").kind_case(), pb::Value::kNullValue);
  // UTC milliseconds: 1.797e12 is far below 2^53, so a double holds them exactly.
  EXPECT_EQ(number(risk, "stamp_utc_ms"), 1'797'163'200'000.0);
  EXPECT_EQ(number(risk, "arrival_utc_ms"), 1'797'163'200'002.0);
  EXPECT_EQ(risk.fields().at("advice_text").string_value(),
            "Alter course to 090 deg at 5.6 kn: p95 max roll 7.4 deg");
  // The binomial standard error of P(>25 deg) = 0.25 from 16 members: sqrt(0.25 * 0.75 / 16).
  const pb::Struct& exceedance =
      risk.fields().at("exceedance").list_value().values(0).struct_value();
  EXPECT_NEAR(number(exceedance, "standard_error"), std::sqrt(0.25 * 0.75 / 16.0), 1e-15);
  EXPECT_NEAR(number(child(json, "trend_point"), "expected_max_roll_deg"), 22.0, 1e-9);

  // An older evaluation changes nothing and is not numbered; a newer one is seq 2.
  EXPECT_FALSE(page.apply(received(head_sea_risk(6, kEpoch - 1), kEpoch)));
  const auto next = page.apply(received(head_sea_risk(8, kEpoch + 1), kEpoch));
  ASSERT_TRUE(next);
  EXPECT_EQ(number(parsed(*next), "seq"), 2.0);
  EXPECT_EQ(page.seq(), 2U);
}

TEST(BridgePage, SnapshotCarriesTheActiveAlertsTheTrendAndItsSeq) {
  BridgePage page(2);
  page.apply(received(head_sea_risk(1, kEpoch), kEpoch));
  page.apply(received(head_sea_risk(2, kEpoch + 1), kEpoch));
  page.apply(received(head_sea_risk(3, kEpoch + 2), kEpoch));
  ASSERT_TRUE(page.apply(received(
      roll_alert(1, ra::AlertState::kActiveUnacknowledged, ra::AlertPriority::kAlarm), kEpoch)));
  // The same revision again is a repeat: no update.
  EXPECT_FALSE(page.apply(received(
      roll_alert(1, ra::AlertState::kActiveUnacknowledged, ra::AlertPriority::kAlarm), kEpoch)));
  const std::vector<std::string> texts = page.snapshot(kEpoch + 1'000'000'000, true);
  ASSERT_EQ(texts.size(), 2U);
  const pb::Struct snapshot = parsed(texts[0]);
  EXPECT_EQ(snapshot.fields().at("kind").string_value(), "snapshot");
  EXPECT_EQ(number(snapshot, "seq"), 4.0);
  EXPECT_EQ(snapshot.fields().at("trend").list_value().values_size(), 2);  // trend_length 2
  const auto& alerts = snapshot.fields().at("alerts").list_value();
  ASSERT_EQ(alerts.values_size(), 1);
  const pb::Struct& alert = alerts.values(0).struct_value();
  EXPECT_EQ(alert.fields().at("priority").string_value(), "alarm");
  EXPECT_EQ(alert.fields().at("state").string_value(), "active_unacknowledged");
  EXPECT_TRUE(alert.fields().at("can_acknowledge").bool_value());
  EXPECT_TRUE(alert.fields().at("can_silence").bool_value());
  const pb::Struct status = parsed(texts[1]);
  EXPECT_EQ(status.fields().at("kind").string_value(), "status");
  EXPECT_FALSE(status.fields().at("data_stale").bool_value());  // 1 s after the last message

  // Five seconds without any message is "no data" (stale_after_s 5 by default).
  EXPECT_TRUE(
      parsed(page.status(kEpoch + 5'100'000'000, true)).fields().at("data_stale").bool_value());
}

TEST(BridgePage, AcknowledgeAndSilenceBecomeAlertCommandsOfTheBridgeWorkstation) {
  BridgePage page(60, "bridge-web");
  page.apply(received(
      roll_alert(1, ra::AlertState::kActiveUnacknowledged, ra::AlertPriority::kAlarm), kEpoch));
  const CommandDecision ack =
      page.command(R"({"command": "acknowledge", "id": 3001, "instance": 1})", kEpoch + 5);
  ASSERT_TRUE(std::holds_alternative<ra::AlertCommand>(ack));
  const ra::AlertCommand& command = std::get<ra::AlertCommand>(ack);
  EXPECT_EQ(command.type, ra::AlertCommandType::kAcknowledge);
  EXPECT_EQ(command.id, 3001U);
  EXPECT_EQ(command.instance, 1U);
  EXPECT_EQ(command.stamp_ns, kEpoch + 5);
  EXPECT_EQ(command.source, "bridge-web");
  const CommandDecision silence =
      page.command(R"({"command": "silence", "id": 3001, "instance": 1})", kEpoch);
  ASSERT_TRUE(std::holds_alternative<ra::AlertCommand>(silence));
  EXPECT_EQ(std::get<ra::AlertCommand>(silence).type, ra::AlertCommandType::kSilence);
  const pb::Struct reply = parsed(BridgePage::command_result(ack, true));
  EXPECT_TRUE(reply.fields().at("ok").bool_value());
  EXPECT_EQ(reply.fields().at("text").string_value(), "acknowledge sent for alert 3001.1");
}

std::string refusal(const CommandDecision& decision) {
  const auto* refused = std::get_if<CommandRefusal>(&decision);
  return refused ? refused->text : std::string("(accepted)");
}

TEST(BridgePage, RefusesACautionsAcknowledgementAndBadCommandsByName) {
  BridgePage page;
  ra::Alert caution =
      roll_alert(1, ra::AlertState::kActiveUnacknowledged, ra::AlertPriority::kCaution);
  caution.id = 9100;
  page.apply(received(caution, kEpoch));
  page.apply(received(roll_alert(2, ra::AlertState::kActiveAcknowledged, ra::AlertPriority::kAlarm),
                      kEpoch));
  EXPECT_EQ(refusal(page.command(R"({"command":"acknowledge","id":9100,"instance":1})", kEpoch)),
            "alert 9100.1 is a CAUTION: cautions cannot be acknowledged (IEC 62923, BAM)");
  EXPECT_EQ(refusal(page.command(R"({"command":"silence","id":9100,"instance":1})", kEpoch)),
            "alert 9100.1 is a CAUTION: cautions cannot be silenced (IEC 62923, BAM)");
  EXPECT_EQ(refusal(page.command(R"({"command":"acknowledge","id":3001,"instance":1})", kEpoch)),
            "alert 3001.1 is ACTIVE-ACKNOWLEDGED: nothing to acknowledge");
  EXPECT_EQ(refusal(page.command(R"({"command":"acknowledge","id":42,"instance":1})", kEpoch)),
            "command: no alert 42.1");
  EXPECT_EQ(refusal(page.command(R"({"command":"reboot","id":3001,"instance":1})", kEpoch)),
            "command: \"command\" must be \"acknowledge\" or \"silence\", got \"reboot\"");
  EXPECT_EQ(refusal(page.command(R"({"command":"silence","instance":1})", kEpoch)),
            "command: \"id\" is missing");
  EXPECT_EQ(refusal(page.command(R"({"command":"silence","id":-3,"instance":1})", kEpoch)),
            "command: \"id\" must be a whole number 0..4294967295, got -3");
  EXPECT_EQ(refusal(page.command(R"({"command":"silence","id":1.5,"instance":1})", kEpoch)),
            "command: \"id\" must be a whole number 0..4294967295, got 1.5");
  EXPECT_EQ(refusal(page.command("not json {", kEpoch)), "command: not a JSON object");
  EXPECT_EQ(refusal(page.command("[1, 2]", kEpoch)), "command: not a JSON object");
  // The page never sees the caution as acknowledgeable either.
  const pb::Struct alert = parsed(page.snapshot(kEpoch, true)[0]);
  for (const auto& value : alert.fields().at("alerts").list_value().values()) {
    if (value.struct_value().fields().at("priority").string_value() == "caution") {
      EXPECT_FALSE(value.struct_value().fields().at("can_acknowledge").bool_value());
      EXPECT_FALSE(value.struct_value().fields().at("can_silence").bool_value());
    }
  }
}

TEST(BridgePage, HealthNamesAFloodingInputAndEveryNewReportIsAnUpdate) {
  BridgePage page;
  ra::HealthReport health;
  health.service = "roll_advisor";
  health.stamp_ns = kEpoch;
  health.state = ra::ServiceState::kDegraded;
  health.state_reason = "rt/nav/state flooding: 400 samples/s (limit 50/s)";
  health.inputs = {ra::InputHealth{}, ra::InputHealth{}};
  health.inputs[0].topic = "rt/nav/state";
  health.inputs[0].state = ra::InputState::kOk;
  health.inputs[1].topic = "rt/env/wave_spectrum";
  health.inputs[1].state = ra::InputState::kStale;
  health.inputs[1].rejected = 3;
  const auto first = page.apply(received(health, kEpoch));
  ASSERT_TRUE(first);
  const pb::Struct json = parsed(*first);
  const auto& inputs = child(json, "health").fields().at("inputs").list_value();
  EXPECT_TRUE(inputs.values(0).struct_value().fields().at("flooding").bool_value());
  EXPECT_FALSE(inputs.values(1).struct_value().fields().at("flooding").bool_value());
  EXPECT_EQ(inputs.values(1).struct_value().fields().at("state").string_value(), "stale");
  EXPECT_EQ(number(inputs.values(1).struct_value(), "rejected"), 3.0);
  // Same state, newer stamp: still news (the ages changed); the same stamp again is not.
  health.stamp_ns += 1'000'000'000;
  EXPECT_TRUE(page.apply(received(health, kEpoch)));
  EXPECT_FALSE(page.apply(received(health, kEpoch)));
}

TEST(BridgePage, StandardErrorOfAnEstimatedProbability) {
  // Binomial: p = 0 or 1 has none; p = 0.5 from 100 members is 0.05; no members is undefined.
  EXPECT_EQ(exceedance_standard_error(0.0, 10), 0.0);
  EXPECT_EQ(exceedance_standard_error(1.0, 10), 0.0);
  EXPECT_NEAR(exceedance_standard_error(0.5, 100), 0.05, 1e-15);
  EXPECT_TRUE(std::isnan(exceedance_standard_error(0.5, 0)));
  EXPECT_TRUE(std::isnan(exceedance_standard_error(1.5, 10)));
}

}  // namespace
}  // namespace sas::bridge_web
