#include "sas/bridge_web/bridge_page.h"

#include <google/protobuf/struct.pb.h>
#include <google/protobuf/util/json_util.h>

#include <cmath>
#include <type_traits>

#include "sas/bridge_display/bridge_lines.h"
#include "sas/core/check.h"

namespace sas::bridge_web {

namespace ra = sas::roll_advisor;
namespace bd = sas::bridge_display;
namespace pb = google::protobuf;

namespace {

// A whole number 0..2^32-1 from a JSON field, or the refusal naming it.
std::variant<std::uint32_t, CommandRefusal> whole_field(const pb::Struct& object,
                                                        const std::string& key) {
  const auto found = object.fields().find(key);
  if (found == object.fields().end()) {
    return CommandRefusal{"command: \"" + key + "\" is missing"};
  }
  const pb::Value& value = found->second;
  const double number = value.number_value();
  if (value.kind_case() != pb::Value::kNumberValue || !(number >= 0.0) || number > 4294967295.0 ||
      std::floor(number) != number) {
    std::string shown;
    pb::util::MessageToJsonString(value, &shown);
    return CommandRefusal{"command: \"" + key + "\" must be a whole number 0..4294967295, got " +
                          shown};
  }
  return static_cast<std::uint32_t>(number);
}

}  // namespace

BridgePage::BridgePage(std::size_t trend_length, std::string source)
    : trend_length_(trend_length), source_(std::move(source)) {
  SAS_THROW_UNLESS(trend_length_ >= 1, "bridge web: trend_length must be >= 1, got ",
                   trend_length_);
  SAS_THROW_UNLESS(!source_.empty(), "bridge web: the command source must not be empty");
}

std::string BridgePage::numbered(const char* kind, const char* key, const io::JsonObject& value) {
  ++seq_;
  return io::JsonObject()
      .set("kind", kind)
      .set("seq", static_cast<double>(seq_))
      .set(key, value)
      .to_string();
}

std::optional<std::string> BridgePage::apply(const bd::ReceivedMessage& received) {
  last_data_ns_ = received.arrival_ns;
  return std::visit(
      [&](const auto& value) -> std::optional<std::string> {
        using T = std::decay_t<decltype(value)>;
        if constexpr (std::is_same_v<T, ra::Alert>) {
          const bd::AlertUpdate update = state_.apply(value);
          if (update != bd::AlertUpdate::kNew && update != bd::AlertUpdate::kChanged) {
            return std::nullopt;
          }
          alert_arrivals_[bd::AlertKey{value.id, value.instance}] = received.arrival_ns;
          return numbered("alert", "alert", alert_json(value, received.arrival_ns));
        } else if constexpr (std::is_same_v<T, ra::RollRisk>) {
          if (!state_.apply(value)) return std::nullopt;
          risk_arrival_ns_ = received.arrival_ns;
          const TrendPoint point{value.stamp_ns, value.expected_max_roll_rad,
                                 value.p95_max_roll_rad};
          trend_.push_back(point);
          while (trend_.size() > trend_length_) trend_.pop_front();
          ++seq_;
          return io::JsonObject()
              .set("kind", "risk")
              .set("seq", static_cast<double>(seq_))
              .set("risk", risk_json(value, received.arrival_ns))
              .set("trend_point", trend_json(point))
              .to_string();
        } else if constexpr (std::is_same_v<T, ra::PolarLookup>) {
          if (!state_.apply(value)) return std::nullopt;
          return numbered("polar", "polar", polar_json(value));
        } else {
          // Every newer report is news for the page (the inputs' ages change), not only a
          // change of state; a repeat or an older one is not.
          const auto held = state_.health().find(value.service);
          if (held != state_.health().end() && value.stamp_ns <= held->second.stamp_ns) {
            return std::nullopt;
          }
          state_.apply(value);
          return numbered("health", "health", health_json(value));
        }
      },
      received.message);
}

std::vector<std::string> BridgePage::snapshot(TimeNs now_ns, bool service_matched) const {
  io::JsonObject json;
  json.set("kind", "snapshot").set("seq", static_cast<double>(seq_));
  if (state_.risk()) json.set("risk", risk_json(*state_.risk(), risk_arrival_ns_));
  if (state_.polar()) json.set("polar", polar_json(*state_.polar()));
  std::vector<io::JsonObject> alerts, health, trend;
  for (const ra::Alert& alert : state_.active_alerts()) {
    const auto arrival = alert_arrivals_.find(bd::AlertKey{alert.id, alert.instance});
    alerts.push_back(alert_json(alert, arrival == alert_arrivals_.end() ? 0 : arrival->second));
  }
  for (const auto& [service, report] : state_.health()) health.push_back(health_json(report));
  for (const TrendPoint& point : trend_) trend.push_back(trend_json(point));
  json.set("alerts", alerts).set("health", health).set("trend", trend);
  return {json.to_string(), status(now_ns, service_matched)};
}

std::string BridgePage::status(TimeNs now_ns, bool service_matched) const {
  const bool stale =
      last_data_ns_ == 0 || static_cast<double>(now_ns - last_data_ns_) * 1e-9 > stale_after_s_;
  return io::JsonObject()
      .set("kind", "status")
      .set("server_time_utc_ms", utc_ms(now_ns))
      .set("last_data_utc_ms", utc_ms(last_data_ns_))
      .set("data_stale", stale)
      .set("stale_after_s", stale_after_s_)
      .set("service_matched", service_matched)
      .to_string();
}

CommandDecision BridgePage::command(const std::string& text, TimeNs now_ns) const {
  pb::Struct object;
  if (!pb::util::JsonStringToMessage(text, &object).ok()) {
    return CommandRefusal{"command: not a JSON object"};
  }
  const auto verb = object.fields().find("command");
  const std::string verb_text = verb == object.fields().end() ? "" : verb->second.string_value();
  if (verb_text != "acknowledge" && verb_text != "silence") {
    return CommandRefusal{"command: \"command\" must be \"acknowledge\" or \"silence\", got \"" +
                          verb_text + "\""};
  }
  const auto id = whole_field(object, "id");
  if (const auto* refusal = std::get_if<CommandRefusal>(&id)) return *refusal;
  const auto instance = whole_field(object, "instance");
  if (const auto* refusal = std::get_if<CommandRefusal>(&instance)) return *refusal;
  const bd::AlertKey key{std::get<std::uint32_t>(id), std::get<std::uint32_t>(instance)};
  const std::string name = std::to_string(key.id) + "." + std::to_string(key.instance);
  const auto held = state_.alerts().find(key);
  if (held == state_.alerts().end()) return CommandRefusal{"command: no alert " + name};
  const ra::Alert& alert = held->second;
  const bool acknowledge = verb_text == "acknowledge";
  // BAM: a caution is neither acknowledged nor silenced (it has no audible signal).
  if (alert.priority == ra::AlertPriority::kCaution) {
    return CommandRefusal{"alert " + name + " is a CAUTION: cautions cannot be " +
                          (acknowledge ? "acknowledged" : "silenced") + " (IEC 62923, BAM)"};
  }
  if (acknowledge ? !can_acknowledge(alert) : !can_silence(alert)) {
    return CommandRefusal{"alert " + name + " is " + bd::state_text(alert.state) + ": nothing to " +
                          verb_text};
  }
  ra::AlertCommand command;
  command.stamp_ns = now_ns;
  command.type = acknowledge ? ra::AlertCommandType::kAcknowledge : ra::AlertCommandType::kSilence;
  command.id = key.id;
  command.instance = key.instance;
  command.source = source_;
  return command;
}

std::string BridgePage::command_result(const CommandDecision& decision, bool sent) {
  io::JsonObject json;
  json.set("kind", "command_result");
  if (const auto* refusal = std::get_if<CommandRefusal>(&decision)) {
    return json.set("ok", false).set("text", refusal->text).to_string();
  }
  const ra::AlertCommand& command = std::get<ra::AlertCommand>(decision);
  const std::string verb =
      command.type == ra::AlertCommandType::kAcknowledge ? "acknowledge" : "silence";
  const std::string key = std::to_string(command.id) + "." + std::to_string(command.instance);
  return json.set("ok", sent)
      .set("command", verb)
      .set("key", key)
      .set("text", sent ? verb + " sent for alert " + key
                        : verb + " NOT sent (DDS refused) for alert " + key)
      .to_string();
}

}  // namespace sas::bridge_web
