#include "mapfkc/format/plan_digest.hpp"

#include <bit>
#include <cstdint>
#include <cstdio>
#include <unordered_set>

#include "mapfkc/format/input_error.hpp"
#include "mapfkc/format/message_text.hpp"

namespace mapfkc {
namespace {

constexpr std::string_view kDigestPrefix = "fnv1a64:";

class Fnv1a64 {
 public:
  void add(std::uint64_t word) {
    for (int byte = 0; byte < 8; ++byte) {  // little-endian, whatever the host
      hash_ ^= (word >> (8 * byte)) & 0xffU;
      hash_ *= 0x100000001b3ULL;
    }
  }
  void add(double value) { add(std::bit_cast<std::uint64_t>(value == 0.0 ? 0.0 : value)); }
  std::uint64_t value() const { return hash_; }

 private:
  std::uint64_t hash_ = 0xcbf29ce484222325ULL;
};

std::string count_text(std::size_t n, const char* noun) {
  return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
}

}  // namespace

std::string plan_digest(const Plan& plan) {
  Fnv1a64 hash;
  for (const PlanAgent& agent : plan.agents) {
    hash.add(static_cast<std::uint64_t>(static_cast<std::int64_t>(agent.id)));
    hash.add(agent.goal.x);
    hash.add(agent.goal.y);
    hash.add(static_cast<std::uint64_t>(agent.states.size()));
    for (const State& s : agent.states) {
      hash.add(s.t);
      hash.add(s.x);
      hash.add(s.y);
      hash.add(s.heading_deg);
      hash.add(s.v);
    }
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hash.value()));
  return std::string(kDigestPrefix) + hex;
}

bool is_plan_digest(const std::string& text) {
  if (text.size() != kDigestPrefix.size() + 16 || !text.starts_with(kDigestPrefix)) return false;
  for (std::size_t i = kDigestPrefix.size(); i < text.size(); ++i) {
    const char c = text[i];
    if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'))) return false;
  }
  return true;
}

void check_report_of_plan(const Report& report, const std::string& report_file, const Plan& plan,
                          const std::string& plan_file) {
  const std::string other = "a report of another plan than " + printable(plan_file, 200) + ": ";
  const std::size_t states = plan.state_count();
  if (report.agents != plan.agents.size() || report.states != states) {
    throw InputError(report_file, "/summary",
                     other + count_text(report.agents, "agent") + ", " +
                         count_text(report.states, "state") + " against the plan's " +
                         count_text(plan.agents.size(), "agent") + ", " +
                         count_text(states, "state"));
  }
  if (report.plan_digest) {
    const std::string digest = plan_digest(plan);
    if (*report.plan_digest != digest) {
      throw InputError(report_file, "/summary/plan_digest",
                       other + "digest " + *report.plan_digest + " against the plan's " + digest +
                           " (same counts, different states)");
    }
  }
  std::unordered_set<int> ids;
  for (const PlanAgent& agent : plan.agents) ids.insert(agent.id);
  for (std::size_t i = 0; i < report.violations.size(); ++i) {
    const Violation& v = report.violations[i];
    for (std::size_t k = 0; k < v.agents.size(); ++k) {
      if (ids.contains(v.agents[k])) continue;
      const std::string where = "/violations/" + std::to_string(i) +
                                (v.agents.size() == 1 ? "/agent" : "/agents/" + std::to_string(k));
      throw InputError(
          report_file, where,
          "agent " + std::to_string(v.agents[k]) + " is not in " + printable(plan_file, 200));
    }
  }
}

}  // namespace mapfkc
