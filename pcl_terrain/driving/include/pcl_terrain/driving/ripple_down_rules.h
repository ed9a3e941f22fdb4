#pragma once
/// \file ripple_down_rules.h
/// \brief Single-classification Ripple-Down Rules for driving actions (seed 003, III C).
///
/// Canonical SCRDR (../shared/reference/texton-and-stepfield.md): a binary tree whose root is a
/// default rule with condition `true`. Inference: if a node's conditions hold, remember its
/// conclusion and go to its except child, else to its if-not child; stop at a null branch; the
/// answer is the conclusion of the last node whose conditions held. A new rule is attached at
/// the null branch where inference stopped, stores the case as its cornerstone, and its
/// conditions must hold for the new case and fail for the cornerstone of the last satisfied rule.

#include <pcl_terrain/driving/driving_errors.h>
#include <pcl_terrain/driving/rdr_case.h>

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

namespace pcl_terrain {

/// \brief One rule: IF all conditions THEN conclusion, with its except and if-not children.
struct RdrRule {
  int id = 0;                            ///< \brief index in rules(); 0 is the default root
  std::vector<RdrCondition> conditions;  ///< \brief ANDed; empty for the root (condition `true`)
  std::string conclusion;                ///< \brief driving action, e.g. "go left"
  std::optional<RdrCase> cornerstone;    ///< \brief the case the rule was made for (root: optional)
  int except_child = -1;                 ///< \brief rule tried when this one holds, -1 if none
  int if_not_child = -1;                 ///< \brief rule tried when this one fails, -1 if none
  int parent = -1;  ///< \brief rule whose except or if-not branch holds this one
};

/// \brief Which branch of a rule.
enum class RdrBranch { Except, IfNot };

/// \brief The answer for a case and how it was reached.
struct RdrInference {
  std::string conclusion;      ///< \brief conclusion of the last rule that held
  std::vector<int> fired;      ///< \brief ids of the rules whose conditions held, root first
  std::vector<int> evaluated;  ///< \brief ids of every rule whose conditions were tested, in order
  int concluding_rule = 0;     ///< \brief fired.back()
  int stopped_at = 0;          ///< \brief last rule evaluated: its branch `stopped_branch` is null
  RdrBranch stopped_branch = RdrBranch::Except;  ///< \brief Except if stopped_at held, else IfNot
};

/// \brief A single-classification RDR tree. Deterministic: the same calls give the same tree,
/// the same answers and byte-identical files.
class RippleDownRules {
 public:
  /// \brief Current rule file format version written by toJson(); fromJson() refuses others.
  static constexpr int kFormatVersion = 1;

  /// \brief A tree holding only the default rule (condition `true`) with this conclusion;
  /// throws std::invalid_argument for an empty conclusion.
  explicit RippleDownRules(const std::string& default_conclusion = "go forward",
                           std::optional<RdrCase> default_cornerstone = std::nullopt);

  /// \brief Names rules may use from now on; throws UnknownFeatureError naming the rule and the
  /// name if an existing rule uses one outside it (the tree is then unchanged). Empty: no check.
  void setVocabulary(const RdrVocabulary& vocabulary);
  /// \brief Names rules may use.
  const RdrVocabulary& getVocabulary() const { return vocabulary_; }

  /// \brief Evaluate the tree for a case (canonical SCRDR, see the file comment).
  RdrInference infer(const RdrCase& c) const;

  /// \brief Knowledge acquisition: the operator says the conclusion for `c` should be
  /// `conclusion` because of `conditions` (ANDed). Attaches a new rule at the null branch where
  /// infer(c) stopped, with `c` as its cornerstone (without its non-finite numbers, which are
  /// unknown either way), and returns its id.
  /// Throws RuleRejectedError if: conditions are empty; the tree already concludes `conclusion`
  /// for `c`; a condition does not hold for `c` ("condition 'x' does not hold for the new case");
  /// or all conditions hold for the cornerstone of the last satisfied rule ("... hold for the
  /// cornerstone of rule 3 ('go left')"). Throws UnknownFeatureError for a name outside the
  /// vocabulary. The tree is unchanged when it throws.
  int addRule(const RdrCase& c, const std::string& conclusion,
              const std::vector<RdrCondition>& conditions);

  /// \brief Candidate conditions that hold for `c` and fail for `cornerstone`, in a fixed order:
  /// features present in c but not in the cornerstone, then features absent in c but present in
  /// it (each sorted by name), then one test per number both have with different values
  /// (`name > m` or `name < m`, m the midpoint), sorted by name. Each candidate alone passes
  /// the cornerstone check. Empty if the two cases cannot be told apart.
  static std::vector<RdrCondition> differenceList(const RdrCase& c, const RdrCase& cornerstone);
  /// \brief differenceList(c, cornerstone of the rule that concludes for c); when that rule has
  /// no cornerstone (the default root): the features present in c, then `not f` for the features
  /// c lists as absent, then `name >= v` (v >= 0) or `name <= v` (v < 0) per finite number.
  std::vector<RdrCondition> candidateConditions(const RdrCase& c) const;

  /// \brief All rules, indexed by id; rules()[0] is the default root.
  const std::vector<RdrRule>& rules() const { return rules_; }
  /// \brief Rule by id; throws std::out_of_range for an unknown id.
  const RdrRule& rule(int id) const;

  /// \brief The rule file content (format "pcl_terrain.rdr", version kFormatVersion).
  nlohmann::json toJson() const;
  /// \brief Tree from rule file content. Throws DrivingFileError with `source` (a file name)
  /// and the rule id for any structural error: wrong format/version, missing or mistyped keys,
  /// bad child ids, a node reachable twice or never, a rule whose conditions do not hold for its
  /// own cornerstone, a cornerstone that the tree no longer decides by its own rule; throws
  /// UnknownFeatureError if `vocabulary` is not empty and a rule names something outside it.
  static RippleDownRules fromJson(const nlohmann::json& j, const std::string& source = "rules",
                                  const RdrVocabulary& vocabulary = {});
  /// \brief Writes toJson() (2-space indent, keys sorted, trailing newline) through a temporary
  /// file and rename; throws DrivingFileError naming the file if that fails (the old file stays).
  void save(const std::string& path) const;
  /// \brief Reads a rule file; throws DrivingFileError naming the file and the line:column of a
  /// parse error, or as fromJson().
  static RippleDownRules load(const std::string& path, const RdrVocabulary& vocabulary = {});

  /// \brief The seed's layout: "IF cond THEN action  [rule n]", EXCEPT children indented by two,
  /// ELSE (if-not siblings) at the rule's own indentation, e.g.
  /// \code
  /// IF true THEN go forward  [rule 0]
  /// EXCEPT
  ///   IF obstacle_front THEN go left  [rule 1]
  ///   EXCEPT
  ///     IF obstacle_left THEN go right  [rule 2]
  ///   ELSE
  ///     IF hole_front THEN reverse  [rule 3]
  /// \endcode
  std::string toText() const;

 private:
  std::vector<RdrRule> rules_;
  RdrVocabulary vocabulary_;
};

}  // namespace pcl_terrain
