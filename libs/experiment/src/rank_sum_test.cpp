#include <taugait/experiment/rank_sum_test.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace taugait::experiment {

namespace {

void check(const std::vector<double>& v, const char* which) {
  if (v.empty()) throw std::invalid_argument(std::string("rank-sum test: sample ") + which + " is empty");
  for (double x : v)
    if (!std::isfinite(x))
      throw std::invalid_argument(std::string("rank-sum test: sample ") + which + " is not finite");
}

double choose(std::size_t n, std::size_t k) {
  double c = 1;
  for (std::size_t i = 1; i <= k; ++i) c = c * static_cast<double>(n - k + i) / static_cast<double>(i);
  return c;
}

}  // namespace

std::string RankSumTest::method() const {
  return exact ? "Mann-Whitney U, exact" : "Mann-Whitney U, normal approximation";
}

RankSumTest mann_whitney_u(const std::vector<double>& a, const std::vector<double>& b, std::size_t exact_max_total) {
  check(a, "1");
  check(b, "2");
  RankSumTest t;
  t.n1 = a.size();
  t.n2 = b.size();
  const std::size_t n = t.n1 + t.n2;
  std::vector<double> pooled(a);
  pooled.insert(pooled.end(), b.begin(), b.end());
  // Mid-ranks, 1-based.
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) { return pooled[x] < pooled[y]; });
  std::vector<double> rank(n);
  double tie_term = 0;  // sum of t^3 - t over tie groups
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i;
    while (j + 1 < n && pooled[order[j + 1]] == pooled[order[i]]) ++j;
    const double mid = (static_cast<double>(i + j) + 2) / 2;
    for (std::size_t k = i; k <= j; ++k) rank[order[k]] = mid;
    const double tg = static_cast<double>(j - i + 1);
    tie_term += tg * tg * tg - tg;
    i = j + 1;
  }
  const double n1 = static_cast<double>(t.n1), n2 = static_cast<double>(t.n2);
  auto u_of = [&](double rank_sum) { return rank_sum - n1 * (n1 + 1) / 2; };
  double r1 = 0;
  for (std::size_t i = 0; i < t.n1; ++i) r1 += rank[i];
  t.u = u_of(r1);
  t.effect = t.u / (n1 * n2);
  const double centre = n1 * n2 / 2;
  const double observed = std::abs(t.u - centre);

  if (n <= exact_max_total) {
    // Doubled mid-ranks are integers. ways[k][s]: the number of ways to choose k of the pooled
    // values whose doubled ranks sum to s. The first sample's doubled rank sum is as extreme as
    // observed when it is at least as far from its mean n1 (n + 1).
    t.exact = true;
    std::vector<long> doubled(n);
    long top = 0;
    for (std::size_t i = 0; i < n; ++i) {
      doubled[i] = std::lround(2 * rank[i]);
      top += doubled[i];
    }
    std::vector<std::vector<long double>> ways(t.n1 + 1, std::vector<long double>(static_cast<std::size_t>(top) + 1));
    ways[0][0] = 1;
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t k = std::min(i + 1, t.n1); k >= 1; --k)
        for (long s = top - doubled[i]; s >= 0; --s)
          if (ways[k - 1][static_cast<std::size_t>(s)] != 0)
            ways[k][static_cast<std::size_t>(s + doubled[i])] += ways[k - 1][static_cast<std::size_t>(s)];
    long w = 0;
    for (std::size_t i = 0; i < t.n1; ++i) w += doubled[i];
    const long mean2 = static_cast<long>(t.n1 * (n + 1));
    const long far = std::labs(w - mean2);
    long double total = 0, extreme = 0;
    for (long s = 0; s <= top; ++s) {
      const long double c = ways[t.n1][static_cast<std::size_t>(s)];
      total += c;
      if (std::labs(s - mean2) >= far) extreme += c;
    }
    t.p_two_sided = static_cast<double>(extreme / total);
  } else {
    const double variance =
        n1 * n2 / 12 * (static_cast<double>(n + 1) - tie_term / (static_cast<double>(n) * static_cast<double>(n - 1)));
    if (variance <= 0) {
      t.p_two_sided = 1;
    } else {
      const double z = std::max(0.0, observed - 0.5) / std::sqrt(variance);
      t.p_two_sided = std::min(1.0, std::erfc(z / std::sqrt(2.0)));
    }
  }
  return t;
}

double smallest_two_sided_p(std::size_t n1, std::size_t n2) {
  return std::min(1.0, 2 / choose(n1 + n2, n1));
}

Summary summarize(const std::vector<double>& v) {
  Summary s;
  s.n = v.size();
  if (v.empty()) return s;
  s.min = *std::min_element(v.begin(), v.end());
  s.max = *std::max_element(v.begin(), v.end());
  s.mean = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
  if (v.size() > 1) {
    double ss = 0;
    for (double x : v) ss += (x - s.mean) * (x - s.mean);
    s.stddev = std::sqrt(ss / static_cast<double>(v.size() - 1));
  }
  return s;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

}  // namespace taugait::experiment
