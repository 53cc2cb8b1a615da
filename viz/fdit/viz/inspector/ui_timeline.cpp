#include <imgui.h>

#include <exception>
#include <sstream>

#include "fdit/viz/inspector/inspector_fonts.h"
#include "fdit/viz/inspector/ui_parts.h"

namespace fdit::viz {
namespace {

// The --pick rules, in query_pick's order.
std::vector<std::string> pickRules() {
  std::vector<std::string> names;
  std::istringstream in(pickRuleNames());
  std::string name;
  while (std::getline(in, name, ',')) names.push_back(name.substr(name.find_first_not_of(' ')));
  return names;
}

// Runs a navigator move on the next state; `refusal` is what the timeline says when the
// trace has nowhere to go.
template <class Move>
void move(UiFrame& ui, const char* refusal, Move m) {
  try {
    if (!m()) ui.status = refusal;
  } catch (const std::exception& e) {
    ui.status = e.what();
  }
}

// A row's name in a fixed column, so the sliders line up.
void rowLabel(const char* name) {
  ImGui::AlignTextToFramePadding();
  ImGui::TextDisabled("%s", name);
  ImGui::SameLine(54);
}

// Widths of the query row's parts: the move buttons before the slider, the finders after it.
constexpr float kMoves = 54 + 2 * 40 + 2 * 28 + 4 * 7, kFinders = 2 * 92 + 150 + 56 + 4 * 7;
constexpr float kSliderAtLeast = 180;

}  // namespace

bool timelineIsNarrow(double width) {
  return width - 2 * 10 < kMoves + kSliderAtLeast + kFinders;
}

void drawTimeline(UiFrame& ui, int& pick_rule, bool narrow) {
  TraceNavigator& nav = ui.session.navigator();
  const Moment& m = ui.shown.moment;
  const bool at_query = m.kind == Moment::Kind::kQuery && ui.frame.query;
  const float button = ImGui::GetFrameHeight() * 1.3f;

  ImGui::PushFont(ui.fonts.ui_bold);
  ImGui::TextUnformatted(momentLine(ui.shown, ui.frame).c_str());
  ImGui::PopFont();
  ImGui::SameLine();
  if (!ui.status.empty()) {
    ImGui::TextColored(ImVec4(1.0f, 0.62f, 0.25f, 1), "%s", ui.status.c_str());
  } else {
    ImGui::TextDisabled(
        "   \xE2\x86\x90 \xE2\x86\x92 step   \xE2\x86\x91 \xE2\x86\x93 query   "
        "PgUp PgDn refined query   Home End first/last   (replay %.1f ms)",
        ui.session.lastReplayMs());
  }

  // Batches: the state once each is done, and the end of the run.
  const auto& batches = nav.batches();
  rowLabel("batch");
  if (ImGui::Button("\xE2\x97\x80##batch", ImVec2(button, 0))) {
    move(ui, "no batch before this", [&] { return nav.previousBatch(ui.next); });
  }
  ImGui::SameLine();
  if (ImGui::Button("\xE2\x96\xB6##batch", ImVec2(button, 0))) {
    move(ui, "no batch after this", [&] { return nav.nextBatch(ui.next); });
  }
  ImGui::SameLine();
  if (!batches.empty()) {
    int b = static_cast<int>(m.kind == Moment::Kind::kBatch ? m.batch : ui.frame.batch);
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - 90);
    const std::string format = "after batch %d of " + std::to_string(batches.back());
    if (ImGui::SliderInt("##batch", &b, static_cast<int>(batches.front()),
                         static_cast<int>(batches.back()), format.c_str())) {
      nav.toBatch(ui.next, static_cast<std::uint32_t>(b));
    }
    ImGui::SameLine();
  }
  if (ImGui::Button("end of run", ImVec2(-1, 0))) nav.toFinal(ui.next);

  // Queries: by position in the trace (their numbers, usually the same).
  const auto& queries = nav.queries();
  rowLabel("query");
  ImGui::BeginDisabled(queries.empty());
  if (ImGui::Button("first", ImVec2(button * 1.4f, 0))) {
    move(ui, "this is the first query", [&] { return nav.firstQuery(ui.next); });
  }
  ImGui::SameLine();
  if (ImGui::Button("\xE2\x97\x80##query", ImVec2(button, 0))) {
    move(ui, "no query before this", [&] { return nav.previousQuery(ui.next); });
  }
  ImGui::SameLine();
  if (ImGui::Button("\xE2\x96\xB6##query", ImVec2(button, 0))) {
    move(ui, "no query after this", [&] { return nav.nextQuery(ui.next); });
  }
  ImGui::SameLine();
  if (ImGui::Button("last", ImVec2(button * 1.4f, 0))) {
    move(ui, "this is the last query", [&] { return nav.lastQuery(ui.next); });
  }
  ImGui::SameLine();
  if (!queries.empty()) {
    const auto at = at_query ? nav.position(m.query) : std::nullopt;
    int p = at ? static_cast<int>(*at) : 0;
    const std::string format =
        at ? "query " + std::to_string(m.query) + " of " + std::to_string(queries.back())
           : std::string("(no query shown)");
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - (narrow ? 0 : kFinders));
    if (ImGui::SliderInt("##query", &p, 0, static_cast<int>(queries.size()) - 1, format.c_str())) {
      move(ui, "", [&] {
        nav.toQuery(ui.next, queries[static_cast<std::size_t>(p)]);
        return true;
      });
    }
    if (!narrow) ImGui::SameLine();
  }
  if (narrow) rowLabel("find");
  if (ImGui::Button("\xE2\x97\x80 refined", ImVec2(92, 0))) {
    move(ui, "no refined query before this", [&] { return nav.previousRefinedQuery(ui.next); });
  }
  ImGui::SameLine();
  if (ImGui::Button("refined \xE2\x96\xB6", ImVec2(92, 0))) {
    move(ui, "no refined query after this", [&] { return nav.nextRefinedQuery(ui.next); });
  }
  ImGui::SameLine();
  static const std::vector<std::string> rules = pickRules();
  ImGui::SetNextItemWidth(150);
  if (ImGui::BeginCombo("##pick", rules[static_cast<std::size_t>(pick_rule)].c_str())) {
    for (std::size_t i = 0; i < rules.size(); ++i) {
      if (ImGui::Selectable(rules[i].c_str(), static_cast<int>(i) == pick_rule)) {
        pick_rule = static_cast<int>(i);
      }
    }
    ImGui::EndCombo();
  }
  ImGui::SameLine();
  if (ImGui::Button("pick", ImVec2(-1, 0))) {
    const std::string& rule = rules[static_cast<std::size_t>(pick_rule)];
    move(ui, "no query qualifies (none was refined)",
         [&] { return nav.pick(ui.next, parsePickRule(rule)); });
  }
  ImGui::EndDisabled();

  // Steps of the shown query.
  rowLabel("step");
  ImGui::BeginDisabled(!at_query);
  if (ImGui::Button("\xE2\x97\x80##step", ImVec2(button, 0))) {
    move(ui, "no step before this", [&] { return nav.previousStep(ui.next); });
  }
  ImGui::SameLine();
  if (ImGui::Button("\xE2\x96\xB6##step", ImVec2(button, 0))) {
    move(ui, "no step after this", [&] { return nav.nextStep(ui.next); });
  }
  ImGui::SameLine();
  const int steps = at_query ? static_cast<int>(ui.frame.query->steps.size()) : 1;
  int s = at_query ? static_cast<int>(m.step) : 0;
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - 100);
  const std::string format =
      at_query ? "step %d of 0\xE2\x80\x93" + std::to_string(steps - 1) : std::string("(no query)");
  if (ImGui::SliderInt("##step", &s, 0, steps - 1, format.c_str()) && at_query) {
    ui.next.moment.step = static_cast<std::size_t>(s);
    ui.next.highlighted_charge.reset();
  }
  ImGui::SameLine();
  if (ImGui::Button("chosen", ImVec2(-1, 0)) && at_query) {
    ui.next.moment.step = ui.frame.query->chosen_step;
  }
  ImGui::EndDisabled();
}

}  // namespace fdit::viz
