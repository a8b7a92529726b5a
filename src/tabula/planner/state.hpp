// tabula::planner — bit-packed states and the operations on them.
//
// A state is a bit vector over the task's facts, packed in 64-bit words (fact f is bit f % 64 of
// word f / 64; unused high bits are zero). StateView is a read-only view of one state's words.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "tabula/planner/task.hpp"

namespace tabula::planner {

using Word = std::uint64_t;
using StateView = std::span<const Word>;
using PackedState = std::vector<Word>;

inline int words_for(int num_facts) { return (num_facts + 63) / 64; }

inline bool holds(StateView s, FactId f) { return (s[f >> 6] >> (f & 63)) & 1u; }
inline void set_fact(std::span<Word> s, FactId f) { s[f >> 6] |= Word{1} << (f & 63); }
inline void clear_fact(std::span<Word> s, FactId f) { s[f >> 6] &= ~(Word{1} << (f & 63)); }

/// True when every fact of the (sorted) list holds.
bool holds_all(StateView s, const std::vector<FactId>& facts);

/// The initial facts, with the derived facts computed from them (axioms.hpp).
PackedState initial_state(const Task& task);
bool is_goal(const Task& task, StateView s);
bool is_applicable(const Operator& op, StateView s);

/// Writes the successor of s under op into out (out.size() == s.size()); s and out may not alias.
/// Derived facts are left as in s: a task with axioms needs AxiomEvaluator::evaluate(out) next.
void apply(const Operator& op, StateView s, std::span<Word> out);

/// The true facts of s, ascending.
std::vector<FactId> true_facts(StateView s, int num_facts);

/// All operators applicable in s, ascending by id.
void applicable_operators(const Task& task, StateView s, std::vector<OperatorId>& out);

}  // namespace tabula::planner
