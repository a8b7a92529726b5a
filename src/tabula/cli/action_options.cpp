#include "action_options.hpp"

#include "option_checks.hpp"

namespace tabula::cli {

void add_action_options(CLI::App* sub, ActionArguments& args) {
  sub->add_option("--actions", args.actions,
                  "action model: paper (one grasp per object, 4 push directions: the paper's "
                  "facts, costs and plans exactly) or extended (more push directions)")
      ->check(CLI::IsMember({"paper", "extended"}))
      ->capture_default_str();
  sub->add_option("--push-directions", args.push_directions,
                  "push directions per object, a multiple of 4 in [" +
                      std::to_string(predicates::kMinPushDirections) + ", " +
                      std::to_string(predicates::kMaxPushDirections) +
                      "]: the principal axes, then evenly spaced angles (default: 4 with "
                      "--actions paper, 8 with extended)")
      ->check(integer_in(predicates::kMinPushDirections, predicates::kMaxPushDirections))
      ->check(CLI::Validator(
          [](const std::string& text) -> std::string {
            // integer_in ran first: the text is a decimal integer in range.
            return std::stoi(text) % predicates::kPaperPushDirections == 0
                       ? ""
                       : "expected a multiple of 4, got " + text;
          },
          "MULTIPLE OF 4"));
}

predicates::ActionModel action_model_of(const ActionArguments& args) {
  predicates::ActionModel model =
      args.actions == "paper" ? predicates::ActionModel::paper() : predicates::ActionModel::extended();
  if (args.push_directions > 0) model.push_directions = args.push_directions;
  return model;
}

}  // namespace tabula::cli
