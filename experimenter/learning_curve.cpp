// `autoexp learning-curve`: the per-batch figures and the matched control comparison.
#include "experimenter/learning_curve.h"

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <map>
#include <memory>

#include "experimenter/internal/sqlite.h"
#include "experimenter/report_sections.h"
#include "recorder/error.h"

namespace autoexp::experimenter {
namespace {
using report::mean_estimate;
using report::rate_estimate;

bool finished(const EpisodeInfo& e) {
  return e.status != "planned" && e.status != "running" && e.status != "interrupted";
}

double failure_count(const EpisodeInfo& e) {
  double n = 0;
  for (const auto& [cls, count] : e.failures) n += static_cast<double>(count);
  return n;
}

double placed_share(const EpisodeInfo& e) {
  return e.tasks_total > 0
             ? static_cast<double>(e.tasks_placed) / static_cast<double>(e.tasks_total)
             : 0.0;
}

BatchFigures figures(const std::string& batch, bool control,
                     const std::vector<const EpisodeInfo*>& episodes) {
  BatchFigures f;
  f.batch = batch;
  f.control = control;
  f.episodes = static_cast<long long>(episodes.size());
  std::int64_t set = 0, placed = 0, tasks = 0;
  std::vector<double> failures, durations;
  for (const EpisodeInfo* e : episodes) {
    set += e->success ? 1 : 0;
    placed += e->tasks_placed;
    tasks += e->tasks_total;
    failures.push_back(failure_count(*e));
    if (e->duration_sim) durations.push_back(*e->duration_sim);
  }
  f.success = rate_estimate(set, f.episodes);
  f.tasks_placed = rate_estimate(placed, tasks);
  f.failures = mean_estimate(failures);
  f.duration = mean_estimate(durations);
  return f;
}

std::string interval(const Estimate& e, const char* format) {
  if (e.n == 0) return "-";
  return fmt::format(fmt::runtime(std::string(format) + " [" + format + ", " + format + "]"),
                     e.value, e.low, e.high);
}

}  // namespace

LearningCurve learning_curve(const std::vector<EpisodeInfo>& episodes) {
  LearningCurve curve;
  // Batches in the order of their first episode; "" (no models yet) is batch 0.
  std::vector<std::string> order;
  for (const auto& e : episodes) {
    if (std::find(order.begin(), order.end(), e.model_version) == order.end()) {
      order.push_back(e.model_version);
    }
  }
  auto label = [](const std::string& version) {
    return version.empty() ? std::string("batch 0") : version;
  };
  for (const bool control : {false, true}) {
    for (const auto& version : order) {
      std::vector<const EpisodeInfo*> members;
      for (const auto& e : episodes) {
        if (e.model_version == version && e.is_control == control && finished(e)) {
          members.push_back(&e);
        }
      }
      if (!members.empty()) curve.batches.push_back(figures(label(version), control, members));
    }
  }
  std::map<std::int64_t, const EpisodeInfo*> by_id;
  for (const auto& e : episodes) by_id[e.id] = &e;
  for (const auto& version : order) {
    std::vector<double> fb, fa, db, da, pb, pa, fd, dd, pd;
    for (const auto& e : episodes) {
      if (e.model_version != version || !e.is_control || !e.control_of || !finished(e)) continue;
      const auto original = by_id.find(*e.control_of);
      if (original == by_id.end() || !finished(*original->second)) continue;
      const EpisodeInfo& before = *original->second;
      fb.push_back(failure_count(before));
      fa.push_back(failure_count(e));
      fd.push_back(fa.back() - fb.back());
      pb.push_back(placed_share(before));
      pa.push_back(placed_share(e));
      pd.push_back(pa.back() - pb.back());
      if (before.duration_sim && e.duration_sim) {
        db.push_back(*before.duration_sim);
        da.push_back(*e.duration_sim);
        dd.push_back(da.back() - db.back());
      }
    }
    if (fb.empty()) continue;
    MatchedFigures m;
    m.batch = label(version);
    m.pairs = static_cast<long long>(fb.size());
    m.failures_before = mean_estimate(fb);
    m.failures_after = mean_estimate(fa);
    m.duration_before = mean_estimate(db);
    m.duration_after = mean_estimate(da);
    m.placed_before = mean_estimate(pb);
    m.placed_after = mean_estimate(pa);
    m.failures_change = mean_estimate(fd);
    m.duration_change = mean_estimate(dd);
    m.placed_change = mean_estimate(pd);
    curve.matched.push_back(m);
  }
  return curve;
}

std::vector<std::string> bar_verdict(const MatchedFigures& m) {
  auto reduced = [&](const char* what, const Estimate& before, const Estimate& after,
                     const Estimate& change, double bound, const char* format) {
    const double ratio = before.value > 0 ? after.value / before.value : 1.0;
    const bool met = ratio <= bound && change.high < 0;
    return fmt::format(fmt::runtime(std::string("{}: ") + format + " -> " + format +
                                    ", x{:.2f} (at most x{:.2f}), paired change {}: {}"),
                       what, before.value, after.value, ratio, bound, interval(change, "{:+.1f}"),
                       met ? "met" : "not met");
  };
  const bool higher = m.placed_after.value > m.placed_before.value;
  const bool apart = m.placed_after.low > m.placed_before.high;
  return {reduced("failures/episode", m.failures_before, m.failures_after, m.failures_change, 0.5,
                  "{:.1f}"),
          reduced("sim. duration s", m.duration_before, m.duration_after, m.duration_change, 0.8,
                  "{:.0f}"),
          fmt::format("tasks placed: {} -> {}, {}, paired change {}: {}",
                      interval(m.placed_before, "{:.2f}"), interval(m.placed_after, "{:.2f}"),
                      !higher ? "not higher"
                      : apart ? "higher, the intervals apart"
                              : "higher, the intervals overlap",
                      interval(m.placed_change, "{:+.2f}"), higher && apart ? "met" : "not met")};
}

std::string format_learning_curve(const LearningCurve& curve) {
  std::string out;
  out += fmt::format("{:<28} {:>4}  {:<22} {:<22} {:<24} {:<24}\n", "batch", "n", "table set [95%]",
                     "tasks placed [95%]", "failures/episode [95%]", "sim. duration s [95%]");
  for (const auto& b : curve.batches) {
    out += fmt::format("{:<28} {:>4}  {:<22} {:<22} {:<24} {:<24}\n",
                       b.batch + (b.control ? " (control)" : ""), b.episodes,
                       interval(b.success, "{:.2f}"), interval(b.tasks_placed, "{:.2f}"),
                       interval(b.failures, "{:.1f}"), interval(b.duration, "{:.0f}"));
  }
  if (curve.matched.empty()) {
    out += "\nno control episodes yet: nothing to compare with batch 0 on matched tasks\n";
    return out;
  }
  out += "\nmatched: control episodes vs the batch-0 episodes they re-run (same seed, variance)\n";
  out +=
      fmt::format("{:<20} {:>5}  {:<22} {:<22} {:<22} {:<6} {:<18} {:<18} {:<20} {:<6} {:<12}\n",
                  "batch", "pairs", "failures/ep b0", "failures/ep now", "paired change", "ratio",
                  "duration b0", "duration now", "paired change", "ratio", "placed b0→now");
  for (const auto& m : curve.matched) {
    auto ratio = [](const Estimate& after, const Estimate& before) {
      return before.value > 0 ? fmt::format("{:.2f}", after.value / before.value)
                              : std::string("-");
    };
    out += fmt::format(
        "{:<20} {:>5}  {:<22} {:<22} {:<22} {:<6} {:<18} {:<18} {:<20} {:<6} {:.2f}→{:.2f}\n",
        m.batch, m.pairs, interval(m.failures_before, "{:.1f}"),
        interval(m.failures_after, "{:.1f}"), interval(m.failures_change, "{:+.1f}"),
        ratio(m.failures_after, m.failures_before), interval(m.duration_before, "{:.0f}"),
        interval(m.duration_after, "{:.0f}"), interval(m.duration_change, "{:+.0f}"),
        ratio(m.duration_after, m.duration_before), m.placed_before.value, m.placed_after.value);
  }
  const MatchedFigures& last = curve.matched.back();
  out += fmt::format("\nthe bar (issue 8), {} vs batch 0 on {} matched tasks:\n", last.batch,
                     last.pairs);
  for (const auto& line : bar_verdict(last)) out += "  " + line + "\n";
  return out;
}

void add_learning_curve_command(CLI::App& app) {
  struct Args {
    std::string archive;
    std::int64_t campaign = 0;
  };
  auto a = std::make_shared<Args>();
  auto* cmd = app.add_subcommand(
      "learning-curve",
      "Per batch: table set, tasks placed, failures/episode, duration (95% intervals); control "
      "episodes against the batch-0 episodes they re-run");
  cmd->add_option("--archive", a->archive, "Campaign archive")->required();
  cmd->add_option("--campaign", a->campaign, "Campaign id (default: the latest)");
  cmd->callback([a] {
    try {
      const AskArchive archive(a->archive);
      const CampaignInfo c = archive.campaign(
          a->campaign > 0 ? std::optional<std::int64_t>(a->campaign) : std::nullopt);
      std::printf("campaign %lld\n%s", static_cast<long long>(c.id),
                  format_learning_curve(learning_curve(archive.episodes(c.id))).c_str());
    } catch (const AskError& e) {
      std::fprintf(stderr, "autoexp learning-curve: %s\n", e.what());
      throw CLI::RuntimeError(2);
    } catch (const recorder::RecorderError& e) {
      std::fprintf(stderr, "autoexp learning-curve: %s\n", e.what());
      throw CLI::RuntimeError(2);
    } catch (const internal::SqliteError& e) {
      std::fprintf(stderr, "autoexp learning-curve: %s\n", e.what());
      throw CLI::RuntimeError(2);
    }
  });
}

}  // namespace autoexp::experimenter
