#include <taugait/evolution/population.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <string>

#include <taugait/evolution/distance.hpp>
#include <taugait/evolution/errors.hpp>
#include <taugait/evolution/reproduction.hpp>

namespace taugait::evolution {

Population::Population(const NeatConfig& config, std::uint32_t inputs, std::uint32_t outputs, std::uint64_t seed)
    : config_(config) {
  state_.rng.seed(seed);
  state_.num_inputs = inputs;
  state_.num_outputs = outputs;
  state_.innovations = InnovationRecord(inputs + outputs, 0);
  state_.threshold = config.compatibility_threshold;
  state_.genomes = fresh_genomes();
  speciate();
}

Population::Population(const NeatConfig& config, PopulationState state) : config_(config), state_(std::move(state)) {}

void Population::speciate() {
  // Representatives: a random member of each species' previous generation (NEAT), already held
  // in Species::representative. Species are tried in id order; the first close enough wins.
  for (auto& s : state_.species) s.members.clear();
  for (const auto& g : state_.genomes) {
    Species* home = nullptr;
    for (auto& s : state_.species) {
      if (compatibility_distance(g, s.representative, config_) < state_.threshold) {
        home = &s;
        break;
      }
    }
    if (!home) {
      Species s;
      s.id = state_.next_species_id++;
      s.representative = g;
      s.created = state_.generation;
      s.last_improved = state_.generation;
      state_.species.push_back(std::move(s));
      home = &state_.species.back();
    }
    home->members.push_back(g.id);
  }
  std::erase_if(state_.species, [](const Species& s) { return s.members.empty(); });
  // Move the threshold toward the target species count.
  if (config_.target_species > 0) {
    if (state_.species.size() > config_.target_species) state_.threshold += config_.threshold_step;
    if (state_.species.size() < config_.target_species) {
      state_.threshold = std::max(config_.threshold_min, state_.threshold - config_.threshold_step);
    }
  }
}

const GenerationStats& Population::advance(std::span<const double> fitness) {
  const auto& genomes = state_.genomes;
  if (fitness.size() != genomes.size()) {
    throw InvalidInput("generation " + std::to_string(state_.generation) + ": " + std::to_string(fitness.size()) +
                       " fitness values for " + std::to_string(genomes.size()) + " genomes");
  }
  for (std::size_t i = 0; i < fitness.size(); ++i) {
    if (!std::isfinite(fitness[i]) || fitness[i] < 0) {
      throw InvalidInput("genome " + std::to_string(genomes[i].id) + ": fitness " + std::to_string(fitness[i]) +
                         " is not a finite number >= 0");
    }
  }
  // Statistics of the generation just evaluated.
  GenerationStats st;
  st.generation = state_.generation;
  st.species = static_cast<std::uint32_t>(state_.species.size());
  st.threshold = state_.threshold;
  const std::size_t n = fitness.size();
  std::size_t best = 0;
  double sum = 0, hidden = 0, conns = 0;
  st.worst = fitness[0];
  for (std::size_t i = 0; i < n; ++i) {
    sum += fitness[i];
    if (fitness[i] > fitness[best]) best = i;
    st.worst = std::min(st.worst, fitness[i]);
    for (const auto& c : genomes[i].connections) conns += c.enabled ? 1 : 0;
    hidden += static_cast<double>(genomes[i].nodes.size() - genomes[i].num_inputs - genomes[i].num_outputs);
  }
  st.best = fitness[best];
  st.best_genome = genomes[best].id;
  st.mean = sum / static_cast<double>(n);
  double var = 0;
  for (double f : fitness) var += (f - st.mean) * (f - st.mean);
  st.stddev = std::sqrt(var / static_cast<double>(n));
  st.mean_connections = conns / static_cast<double>(n);
  st.mean_hidden = hidden / static_cast<double>(n);
  if (!state_.champion || st.best > state_.champion->fitness) {
    state_.champion = ChampionRecord{genomes[best], st.best, state_.generation};
  }
  // Species records: best ever and when it last improved.
  std::map<std::uint64_t, double> by_id;
  for (std::size_t i = 0; i < n; ++i) by_id[genomes[i].id] = fitness[i];
  for (auto& s : state_.species) {
    double b = 0;
    for (auto id : s.members) b = std::max(b, by_id[id]);
    if (b > s.best_fitness) {
      s.best_fitness = b;
      s.last_improved = state_.generation;
    }
  }

  std::vector<Genome> children = config_.selection == SelectionScheme::species ? breed_species(fitness)
                                 : config_.selection == SelectionScheme::global_roulette
                                     ? breed_global_roulette(fitness)
                                     : fresh_genomes();
  // New representatives: a random member of each species from the generation just scored.
  std::map<std::uint64_t, const Genome*> genome_by_id;
  for (const auto& g : genomes) genome_by_id[g.id] = &g;
  for (auto& s : state_.species) s.representative = *genome_by_id[s.members[below(state_.rng, s.members.size())]];
  state_.genomes = std::move(children);
  ++state_.generation;
  speciate();
  state_.history.push_back(st);
  return state_.history.back();
}

namespace {

struct Member {
  std::size_t index;  // into the generation's genomes
  double fitness;
};

// Members of each species sorted best first (ties by genome order, so the result is stable).
std::vector<std::vector<Member>> members_by_species(const PopulationState& state, std::span<const double> fitness) {
  std::map<std::uint64_t, std::size_t> index;
  for (std::size_t i = 0; i < state.genomes.size(); ++i) index[state.genomes[i].id] = i;
  std::vector<std::vector<Member>> out;
  for (const auto& s : state.species) {
    std::vector<Member> m;
    for (auto id : s.members) m.push_back({index[id], fitness[index[id]]});
    std::stable_sort(m.begin(), m.end(), [](const Member& a, const Member& b) {
      return a.fitness > b.fitness || (a.fitness == b.fitness && a.index < b.index);
    });
    out.push_back(std::move(m));
  }
  return out;
}

// Largest-remainder apportionment of `total` over `shares` (ties to the lower index).
std::vector<std::uint32_t> apportion(const std::vector<double>& shares, std::uint32_t total) {
  const double sum = std::accumulate(shares.begin(), shares.end(), 0.0);
  std::vector<std::uint32_t> out(shares.size(), 0);
  if (shares.empty()) return out;
  std::vector<std::pair<double, std::size_t>> rem;
  std::uint32_t given = 0;
  for (std::size_t i = 0; i < shares.size(); ++i) {
    const double exact =
        sum > 0 ? total * shares[i] / sum : static_cast<double>(total) / static_cast<double>(shares.size());
    out[i] = static_cast<std::uint32_t>(std::floor(exact));
    given += out[i];
    rem.emplace_back(exact - out[i], i);
  }
  std::stable_sort(rem.begin(), rem.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  for (std::size_t k = 0; given < total; ++k, ++given) ++out[rem[k % rem.size()].second];
  return out;
}

}  // namespace

std::vector<Genome> Population::breed_species(std::span<const double> fitness) {
  const auto groups = members_by_species(state_, fitness);
  const auto& genomes = state_.genomes;
  // Share of each species = mean fitness (sum of explicitly shared fitness f / |species|).
  // Stagnant species get nothing, unless they hold the generation's best genome.
  std::size_t best_species = 0;
  for (std::size_t s = 0; s < groups.size(); ++s) {
    if (groups[s].front().fitness > groups[best_species].front().fitness) best_species = s;
  }
  std::vector<double> shares;
  for (std::size_t s = 0; s < groups.size(); ++s) {
    const auto& sp = state_.species[s];
    const bool stagnant = config_.stagnation_generations > 0 &&
                          state_.generation - sp.last_improved >= config_.stagnation_generations && s != best_species;
    double shared = 0;
    for (const auto& m : groups[s]) shared += m.fitness / static_cast<double>(groups[s].size());
    shares.push_back(stagnant ? 0.0 : shared + 1e-12);  // a zero-fitness species keeps a sliver
  }
  const auto quotas = apportion(shares, config_.population_size);

  std::vector<Genome> children;
  for (std::size_t s = 0; s < groups.size(); ++s) {
    const auto& group = groups[s];
    std::uint32_t quota = quotas[s];
    if (quota == 0) continue;
    // Elites: the best members, unchanged.
    if (config_.species_elitism > 0 && group.size() >= config_.elitism_min_species_size) {
      for (std::size_t e = 0; e < config_.species_elitism && e < group.size() && quota > 0; ++e, --quota) {
        Genome elite = genomes[group[e].index];
        elite.id = new_id();
        children.push_back(std::move(elite));
      }
    }
    const std::size_t survivors = std::max<std::size_t>(
        1, static_cast<std::size_t>(std::ceil(config_.survival_threshold * static_cast<double>(group.size()))));
    for (; quota > 0; --quota) {
      const Member& p = group[below(state_.rng, survivors)];
      const Genome& parent = genomes[p.index];
      Genome child;
      bool crossed = false;
      // NOLINTNEXTLINE(bugprone-branch-clone): one branch per reproduction rule, tested in the RNG's order
      if (survivors == 1 && groups.size() == 1) {
        child = parent;  // nobody to mate with
      } else if (chance(state_.rng, config_.mutation_only_fraction)) {
        child = parent;
      } else if (groups.size() > 1 && chance(state_.rng, config_.interspecies_mating)) {
        std::size_t other = below(state_.rng, groups.size() - 1);
        if (other >= s) ++other;
        const Member& m = groups[other][below(state_.rng, groups[other].size())];
        child = p.fitness >= m.fitness ? crossover(parent, genomes[m.index], 0, config_, state_.rng)
                                       : crossover(genomes[m.index], parent, 0, config_, state_.rng);
        crossed = true;
      } else if (survivors > 1) {
        const Member& m = group[below(state_.rng, survivors)];
        child = p.fitness >= m.fitness ? crossover(parent, genomes[m.index], 0, config_, state_.rng)
                                       : crossover(genomes[m.index], parent, 0, config_, state_.rng);
        crossed = true;
      } else {
        child = parent;
      }
      child.id = new_id();
      mutate_child(child, !crossed || config_.crossover_weight_mutation, config_, state_.innovations, state_.rng);
      children.push_back(std::move(child));
    }
  }
  return children;
}

std::vector<Genome> Population::fresh_genomes() {
  std::vector<Genome> out;
  for (std::uint32_t i = 0; i < config_.population_size; ++i) {
    Genome g = initial_genome(state_.num_inputs, state_.num_outputs, config_, state_.innovations, state_.rng);
    g.id = new_id();
    out.push_back(std::move(g));
  }
  return out;
}

std::vector<Genome> Population::breed_global_roulette(std::span<const double> fitness) {
  const auto groups = members_by_species(state_, fitness);
  const auto& genomes = state_.genomes;
  // Keep members at or above their species' mean; share fitness by the survivors' count.
  struct Candidate {
    std::size_t index;
    std::size_t species;
    double shared;
    double fitness;
  };
  std::vector<Candidate> pool;
  std::vector<std::vector<std::size_t>> pool_by_species(groups.size());
  for (std::size_t s = 0; s < groups.size(); ++s) {
    double mean = 0;
    for (const auto& m : groups[s]) mean += m.fitness;
    mean /= static_cast<double>(groups[s].size());
    std::vector<Member> kept;
    for (const auto& m : groups[s]) {
      if (m.fitness >= mean) kept.push_back(m);
    }
    for (const auto& m : kept) {
      pool_by_species[s].push_back(pool.size());
      pool.push_back({m.index, s, m.fitness / static_cast<double>(kept.size()) + 1e-12, m.fitness});
    }
  }
  auto roulette = [&](const std::vector<std::size_t>& candidates, std::size_t exclude) -> std::size_t {
    double total = 0;
    for (auto c : candidates) total += c == exclude ? 0 : pool[c].shared;
    double x = uniform01(state_.rng) * total;
    for (auto c : candidates) {
      if (c == exclude) continue;
      x -= pool[c].shared;
      if (x < 0) return c;
    }
    for (auto it = candidates.rbegin(); it != candidates.rend(); ++it) {
      if (*it != exclude) return *it;
    }
    return exclude;
  };
  std::vector<std::size_t> everyone(pool.size());
  std::iota(everyone.begin(), everyone.end(), 0);

  std::vector<Genome> children;
  // Elites (0 in the paper's code): the best of each large-enough species.
  if (config_.species_elitism > 0) {
    for (const auto& group : groups) {
      if (group.size() < config_.elitism_min_species_size) continue;
      for (std::size_t e = 0; e < config_.species_elitism && e < group.size(); ++e) {
        if (children.size() >= config_.population_size) break;
        Genome elite = genomes[group[e].index];
        elite.id = new_id();
        children.push_back(std::move(elite));
      }
    }
  }
  while (children.size() < config_.population_size) {
    const std::size_t pi = roulette(everyone, SIZE_MAX);
    const Candidate& p = pool[pi];
    const Genome& parent = genomes[p.index];
    Genome child;
    bool crossed = false;
    // NOLINTNEXTLINE(bugprone-branch-clone): one branch per reproduction rule, tested in the RNG's order
    if (chance(state_.rng, config_.mutation_only_fraction)) {
      child = parent;
    } else if (groups.size() > 1 && chance(state_.rng, config_.interspecies_mating)) {
      std::size_t other = below(state_.rng, groups.size() - 1);
      if (other >= p.species) ++other;
      const auto& options = pool_by_species[other];
      const Candidate& m = pool[options[below(state_.rng, options.size())]];
      child = p.fitness >= m.fitness ? crossover(parent, genomes[m.index], 0, config_, state_.rng)
                                     : crossover(genomes[m.index], parent, 0, config_, state_.rng);
      crossed = true;
    } else if (pool_by_species[p.species].size() > 1) {
      const Candidate& m = pool[roulette(pool_by_species[p.species], pi)];
      child = p.fitness >= m.fitness ? crossover(parent, genomes[m.index], 0, config_, state_.rng)
                                     : crossover(genomes[m.index], parent, 0, config_, state_.rng);
      crossed = true;
    } else {
      child = parent;  // a species of one: weight mutation instead
    }
    child.id = new_id();
    mutate_child(child, !crossed || config_.crossover_weight_mutation, config_, state_.innovations, state_.rng);
    children.push_back(std::move(child));
  }
  return children;
}

}  // namespace taugait::evolution
