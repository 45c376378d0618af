#include "singletrack/batch.hpp"

#include <atomic>
#include <charconv>
#include <cmath>
#include <fstream>
#include <ostream>
#include <sstream>
#include <thread>

#include "singletrack/error.hpp"
#include "singletrack/expectations.hpp"
#include "singletrack/limits.hpp"
#include "singletrack/number_format.hpp"
#include "singletrack/text_format.hpp"

namespace singletrack {

namespace {

BatchResult run_job(const BatchJob& job) {
  BatchResult out;
  try {
    const Scenario scenario = job.scenario_text
                                  ? parse_scenario_text(*job.scenario_text, job.scenario_name,
                                                        job.scenario, job.assignments)
                                  : load_scenario(job.scenario, job.assignments);
    std::ofstream csv;
    std::ostringstream kept;
    std::unique_ptr<CsvTelemetry> sink;
    if (!job.csv.empty()) {
      csv.open(job.csv, std::ios::binary | std::ios::trunc);
      if (!csv) throw InputError(job.csv.string(), "--out-dir", "cannot open for writing");
      sink = std::make_unique<CsvTelemetry>(csv);
    } else if (job.keep_telemetry) {
      sink = std::make_unique<CsvTelemetry>(kept);
    }
    out.summary = run_scenario(scenario, sink.get());
    if (!job.csv.empty()) {
      csv.flush();
      if (!csv) throw InputError(job.csv.string(), "--out-dir", "write failed");
    } else if (job.keep_telemetry) {
      out.telemetry_csv = kept.str();
    }
    if (!job.json.empty()) {
      std::ofstream json(job.json, std::ios::binary | std::ios::trunc);
      json << summary_json(out.summary);
      if (!json) throw InputError(job.json.string(), "--out-dir", "cannot write");
    }
  } catch (const InputError& e) {
    out.exit_code = 2;
    out.error = e.what();
  } catch (const std::exception& e) {
    out.exit_code = 1;
    out.error = e.what();
  }
  return out;
}

}  // namespace

std::vector<BatchResult> run_batch(const std::vector<BatchJob>& jobs, int threads,
                                   const std::function<void()>& on_done) {
  std::vector<BatchResult> results(jobs.size());
  std::atomic<std::size_t> next{0};
  const auto worker = [&] {
    for (std::size_t i = next++; i < jobs.size(); i = next++) {
      results[i] = run_job(jobs[i]);
      if (on_done) on_done();
    }
  };
  const int n = std::max(1, std::min<int>(threads, int(jobs.size())));
  std::vector<std::thread> pool;
  for (int t = 1; t < n; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  return results;
}

double SweepAxis::value(int i) const {
  if (count == 1) return from;
  // Both ends exact: a + (b - a) i / (n - 1) reaches b only up to rounding.
  if (i == count - 1) return to;
  return from + (to - from) * double(i) / double(count - 1);
}

SweepAxis parse_sweep(const std::string& spec) {
  const auto fail = [&](const std::string& why) -> SweepAxis {
    throw InputError("--sweep", spec, why + " (expected KEY=FROM:TO:COUNT)");
  };
  const auto eq = spec.find('=');
  if (eq == std::string::npos || eq == 0) return fail("no KEY=");
  SweepAxis a;
  a.key = spec.substr(0, eq);
  const std::string range = spec.substr(eq + 1);
  const auto c1 = range.find(':'), c2 = c1 == std::string::npos ? c1 : range.find(':', c1 + 1);
  if (c2 == std::string::npos || range.find(':', c2 + 1) != std::string::npos)
    return fail("the range needs two ':'");
  const auto read = [&](const std::string& s, double& v) {
    const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
    return !s.empty() && r.ec == std::errc() && r.ptr == s.data() + s.size() && std::isfinite(v);
  };
  double count = 0;
  if (!read(range.substr(0, c1), a.from) || !read(range.substr(c1 + 1, c2 - c1 - 1), a.to))
    return fail("FROM and TO must be finite numbers");
  if (!read(range.substr(c2 + 1), count) || count != std::floor(count) || count < 1 ||
      count > double(limits::kMaxSweepValues))
    return fail("COUNT must be a whole number from 1 to " +
                std::to_string(limits::kMaxSweepValues));
  a.count = int(count);
  return a;
}

std::vector<std::vector<double>> sweep_grid(const std::vector<SweepAxis>& axes) {
  std::size_t total = 1;
  for (const SweepAxis& a : axes) {
    total *= std::size_t(a.count);
    if (total > limits::kMaxSweepRuns)
      throw InputError("--sweep", a.key,
                       "the grid exceeds " + std::to_string(limits::kMaxSweepRuns) + " runs");
  }
  std::vector<std::vector<double>> grid;
  grid.reserve(total);
  for (std::size_t k = 0; k < total; ++k) {
    std::vector<double> point(axes.size());
    std::size_t rest = k;
    for (std::size_t j = axes.size(); j-- > 0;) {
      point[j] = axes[j].value(int(rest % std::size_t(axes[j].count)));
      rest /= std::size_t(axes[j].count);
    }
    grid.push_back(std::move(point));
  }
  return grid;
}

std::vector<std::string> sweep_assignments(const std::vector<SweepAxis>& axes,
                                           const std::vector<double>& point) {
  std::vector<std::string> out;
  for (std::size_t j = 0; j < axes.size(); ++j)
    out.push_back(axes[j].key + "=" + io::format_double(point[j]));
  return out;
}

Shard parse_shard(const std::string& spec) {
  const auto fail = [&]() -> Shard {
    throw InputError("command line", "--shard",
                     "expected K/N with 1 <= K <= N <= " + std::to_string(limits::kMaxShards) +
                         " (the K-th of N slices, e.g. 3/8), got '" + spec + "'");
  };
  const auto slash = spec.find('/');
  if (slash == std::string::npos) return fail();
  const auto whole = [](const std::string& t, long long& out) {
    if (t.empty() || t.size() > 9 || t.find_first_not_of("0123456789") != std::string::npos)
      return false;
    out = std::stoll(t);
    return true;
  };
  Shard shard;
  if (!whole(spec.substr(0, slash), shard.index) || !whole(spec.substr(slash + 1), shard.count))
    return fail();
  if (shard.count < 1 || shard.count > limits::kMaxShards || shard.index < 1 ||
      shard.index > shard.count)
    return fail();
  return shard;
}

std::pair<std::size_t, std::size_t> shard_range(std::size_t total, const Shard& shard) {
  // floor((K-1) M / N) .. floor(K M / N): contiguous, in order, sizes differing by one at most.
  // (total and K are at most 10^6 each, a sweep's runs and kMaxShards: the product fits.)
  const auto at = [&](long long k) {
    return std::size_t(std::uint64_t(total) * std::uint64_t(k) / std::uint64_t(shard.count));
  };
  return {at(shard.index - 1), at(shard.index)};
}

void write_results_table(std::ostream& out, const std::vector<SweepAxis>& axes,
                         const std::vector<std::vector<double>>& points,
                         const std::vector<std::string>& names,
                         const std::vector<BatchResult>& results) {
  // The figures are the summary's, as [expect.summary] names them (summary_figures).
  const std::size_t figure_count = summary_figures(RunSummary{}).size();
  out << "run";
  for (const SweepAxis& a : axes) out << ',' << io::csv_field(a.key);
  out << ",exit_code";
  for (const auto& [name, value] : summary_figures(RunSummary{})) out << ',' << name;
  out << ",error\n";
  for (std::size_t i = 0; i < results.size(); ++i) {
    const BatchResult& r = results[i];
    out << io::csv_field(names[i]);
    for (std::size_t j = 0; j < axes.size(); ++j)
      out << ',' << (i < points.size() ? io::format_double(points[i][j]) : "");
    out << ',' << r.exit_code;
    if (r.exit_code != 0) {
      // The error as the program printed it: quotes, commas and line breaks kept (RFC 4180).
      out << std::string(figure_count, ',') << ',' << io::csv_field(r.error) << '\n';
      continue;
    }
    for (const auto& [name, value] : summary_figures(r.summary)) {
      out << ',';
      // None (no lap, no finish) is an empty field; counts print as whole numbers.
      if (std::isnan(value)) continue;
      if (value == std::floor(value) && std::fabs(value) < 1e15)
        out << std::llround(value);
      else
        out << io::format_double(value);
    }
    out << ",\n";
  }
}

}  // namespace singletrack
