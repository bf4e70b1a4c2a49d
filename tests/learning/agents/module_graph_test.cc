#include "learning/agents/module_graph.h"

#include <gtest/gtest.h>

#include <fstream>

#include "core/error.h"
#include "learning/agents/condition.h"
#include "file_errors.h"
#include "sim/profile.h"

namespace tooluse::learning {
namespace {

std::string write(const std::string& name, const std::string& text) {
  return testing::write_file("module_graph_test_" + name, text);
}

// The message of loading (and checking against the paper profile's layout).
std::string error_of(const std::string& text) {
  return testing::error_of("module_graph_test_bad", text, [](const std::string& path) {
    auto g = load_module_graph(path);
    auto profile = sim::load_profile("paper");
    const sim::SensoryLayout layout(profile->environment);
    check_against(*g, layout, 12);
  });
}

const char* kTwoModules = R"(description = "two"
[[module]]
name = "a"
input = "motor"
output = "hand"
[[module]]
name = "b"
input = "hand"
output = "stick1"
)";

TEST(ModuleGraph, TheStudysHierarchy) {
  auto g = load_module_graph(sim::assets_dir() + "/architectures/hierarchy.toml");
  ASSERT_EQ(g->modules.size(), 6u);
  EXPECT_EQ(g->name, "hierarchy");
  // mod4's input, S_Object, comes from mod3 or mod6: the tool choice.
  EXPECT_EQ(g->producers[3], (std::vector<int>{2, 5}));
  EXPECT_EQ(g->producers[0], std::vector<int>{});
  EXPECT_EQ(g->producers[1], std::vector<int>{0});
  EXPECT_EQ(g->producers[5], std::vector<int>{4});
  EXPECT_EQ(g->choice_space(), "object");
  EXPECT_EQ(g->choice, ProducerChoice::interest);
  EXPECT_TRUE(g->modules[0].noise);
  EXPECT_FALSE(g->modules[1].noise);
}

TEST(ModuleGraph, DeclaredSpacesAreAnySubsetOfColumns) {
  const std::string path = write("declared", R"(description = "declared"
[spaces]
hand_stick1 = "1-15"
ends = "1-2, 10-11, 20"
[[module]]
name = "a"
input = "motor"
output = "hand_stick1"
[[module]]
name = "b"
input = "hand_stick1"
output = "object"
[[module]]
name = "c"
input = "ends"
output = "boxes"
[[module]]
name = "d"
input = "motor"
output = "ends"
)");
  auto g = load_module_graph(path);
  auto profile = sim::load_profile("cogsci2016");
  const sim::SensoryLayout layout(profile->environment);
  check_against(*g, layout, 12);
  const SpaceDef run = resolve_space(*g, layout, 12, "hand_stick1", 1);
  EXPECT_TRUE(run.contiguous());
  EXPECT_EQ(run.offset, 0);
  EXPECT_EQ(run.size, 15);
  const SpaceDef ends = resolve_space(*g, layout, 12, "ends", 1);
  EXPECT_FALSE(ends.contiguous());
  EXPECT_EQ(ends.columns(), (std::vector<int>{0, 1, 9, 10, 19}));
  std::vector<double> sensory(25), scratch;
  for (int j = 0; j < 25; ++j) sensory[j] = j;
  const auto v = ends.values({}, sensory, scratch);
  EXPECT_EQ(std::vector<double>(v.begin(), v.end()), (std::vector<double>{0, 1, 9, 10, 19}));
  EXPECT_EQ(ends.bounds[4].min, layout.bounds()[19].min);
  const nlohmann::json j = to_json(*g, layout, 12);
  EXPECT_EQ(j["modules"][2]["input_columns"], "1-2, 10-11, 20");
  EXPECT_EQ(j["modules"][0]["output_columns"], "1-15");
  EXPECT_EQ(j["modules"][0]["input_columns"], "motor");
  EXPECT_TRUE(j["choice_space"].is_null());
}

TEST(ModuleGraph, AChoiceWithNothingToChooseIsRefused) {
  // Was: read and ignored.
  EXPECT_EQ(error_of(std::string(kTwoModules) + "[choice]\nrule = \"competence\"\n"),
            "10: choice: no space is produced by several modules here, so there is nothing "
            "to choose; remove [choice]");
  // A condition's own choice keys on such an architecture, the same.
  const std::string arch = write("no_choice", kTwoModules);
  const std::string message = testing::error_of(
      "module_graph_test_condition",
      "description = \"x\"\narchitecture = \"" + arch +
          "\"\nmodule_choice = \"random\"\nchoice = \"competence\"\n",
      [](const std::string& path) { load_condition(path); });
  EXPECT_EQ(message.substr(0, message.find(" '")),
            "4: choice: no space of");
  EXPECT_NE(message.find("is produced by several modules, so there is nothing to choose"),
            std::string::npos)
      << message;
}

TEST(ModuleGraph, MistakesAreFileLineKeyMessages) {
  EXPECT_EQ(error_of("colour = 1\n" + std::string(kTwoModules)), "1: colour: unknown key");
  EXPECT_EQ(error_of(std::string(kTwoModules) + "colour = 1\n"),
            "10: module[1].colour: unknown key");
  EXPECT_EQ(error_of(std::string(kTwoModules) + "[[module]]\nname = \"a\"\ninput = \"hand\"\n"
                                                "output = \"stick2\"\n"),
            "11: module[2].name: two modules are named 'a'");
  EXPECT_EQ(error_of(R"(description = "x"
[[module]]
name = "a"
input = "stick1"
output = "object"
)"),
            "3: module[0].input: no module produces space 'stick1' (and it is not motor): this "
            "module's goals cannot reach the motor space");
  EXPECT_EQ(error_of(R"(description = "x"
[[module]]
name = "a"
input = "object"
output = "stick1"
[[module]]
name = "b"
input = "stick1"
output = "object"
)"),
            "7: module[1].input: a cycle: 'a' produces 'stick1' and depends on 'b'");
  EXPECT_EQ(error_of(R"(description = "x"
[[module]]
name = "a"
input = "motor"
output = "tool"
)"),
            "3: space 'tool': unknown sensory space 'tool' (known: hand, stick1, stick2, object, "
            "boxes); or declare it under [spaces]");
  EXPECT_EQ(error_of(R"(description = "x"
[spaces]
wide = "20-26"
[[module]]
name = "a"
input = "motor"
output = "wide"
)"),
            "3: spaces.wide: column 26 is out of range: the sensory vector has 25 columns");
  EXPECT_EQ(error_of(R"(description = "x"
[spaces]
some = "1-3, 2-5"
)"),
            "3: spaces.some: columns must be ascending and distinct ('1-3, 2-5' repeats or goes "
            "back at 2)");
  EXPECT_EQ(error_of("description = \"x\"\n[spaces]\nnone = \"\"\n"),
            "3: spaces.none: '' is not a list of columns such as \"1-15\" or \"1-6, 10-12\"");
  EXPECT_EQ(error_of("description = \"x\"\n[spaces]\nzero = \"0-3\"\n"),
            "3: spaces.zero: columns count from 1, got 0");
  EXPECT_EQ(error_of("description = \"x\"\n[spaces]\nhand = \"1-3\"\n[[module]]\nname = \"a\"\n"
                     "input = \"motor\"\noutput = \"hand\"\n"),
            "3: spaces.hand: 'hand' is the layout's own space");
  EXPECT_EQ(error_of(R"(description = "x"
[spaces]
wide = "1-12"
[[module]]
name = "a"
input = "motor"
output = "wide"
[[module]]
name = "b"
input = "wide"
output = "hand"
)"),
            "9: module[1]: its input 'wide' and output 'hand' share column 1");
  EXPECT_EQ(error_of("description = \"x\"\n[[module]]\nname = \"a\"\ninput = \"hand\"\n"
                     "output = \"hand\"\n"),
            "5: module[0].output: the input and the output are one space");
  EXPECT_EQ(error_of("description = \"x\"\n[[module]]\nname = \"a\"\ninput = \"hand\"\n"
                     "output = \"motor\"\n"),
            "5: module[0].output: a module's output is a sensory space, not motor");
  EXPECT_EQ(error_of(std::string(kTwoModules) + "[choice]\nrule = \"tool\"\n"),
            "11: choice.rule: unknown choice rule 'tool' (known: interest, competence, "
            "global-interest, random)");
  EXPECT_EQ(error_of(std::string(kTwoModules) + "[choice]\nrule = \"random\"\nepsilon = 1.5\n"),
            "12: choice.epsilon: must be in [0, 1]");
  EXPECT_EQ(error_of("description = \"x\"\nmodule = []\n"),
            "2: module: an architecture has 1 to 32 modules ([[module]] tables), this one 0");
  EXPECT_EQ(error_of(std::string(kTwoModules) + "[choice]\nepsilon = 0.2\n"),
            "10: [choice]: missing key 'rule'");
  EXPECT_EQ(error_of("[[module]]\nname = \"a\"\ninput = \"motor\"\noutput = \"hand\"\n"),
            "1: top level: missing key 'description'");
}

// A module's `model`: "nn" by default, or "lwlr" with its `k` and `sigma`
// (docs/experiments.md); config.json names the model of an LWLR module
// only, so a nearest-neighbour module's record is as it was.
TEST(ModuleGraph, ModulesNameTheirSensorimotorModel) {
  const std::string path = write("models", R"(description = "two"
[[module]]
name = "a"
input = "motor"
output = "hand"
model = "lwlr"
[[module]]
name = "b"
input = "hand"
output = "stick1"
model = "lwlr"
k = 20
sigma = 0.25
[[module]]
name = "c"
input = "stick1"
output = "object"
model = "nn"
)");
  auto g = load_module_graph(path);
  EXPECT_EQ(g->modules[0].model.kind, ModelKind::lwlr);
  EXPECT_EQ(g->modules[0].model.k, 10);
  EXPECT_EQ(g->modules[0].model.sigma, 0.1);
  EXPECT_EQ(g->modules[1].model.k, 20);
  EXPECT_EQ(g->modules[1].model.sigma, 0.25);
  EXPECT_EQ(g->modules[2].model.kind, ModelKind::nn);
  auto profile = sim::load_profile("paper");
  const sim::SensoryLayout layout(profile->environment);
  const nlohmann::json j = to_json(*g, layout, 12);
  EXPECT_EQ(j["modules"][1]["model"], "lwlr");
  EXPECT_EQ(j["modules"][1]["k"], 20);
  EXPECT_EQ(j["modules"][1]["sigma"], 0.25);
  EXPECT_FALSE(j["modules"][2].contains("model"));
  EXPECT_FALSE(j["modules"][2].contains("k"));
}

TEST(ModuleGraph, ModelMistakesAreFileLineKeyMessages) {
  const std::string head =
      "description = \"x\"\n[[module]]\nname = \"a\"\ninput = \"motor\"\n"
      "output = \"hand\"\n";
  EXPECT_EQ(error_of(head + "model = \"gp\"\n"),
            "6: module[0].model: unknown sensorimotor model 'gp' (known: nn, lwlr)");
  EXPECT_EQ(error_of(head + "model = \"lwlr\"\nk = 0\n"),
            "7: module[0].k: must be in 1..1000000, got 0");
  EXPECT_EQ(error_of(head + "model = \"lwlr\"\nsigma = 0\n"),
            "7: module[0].sigma: must be a finite number > 0");
  EXPECT_EQ(error_of(head + "model = \"lwlr\"\nsigma = -0.1\n"),
            "7: module[0].sigma: must be a finite number > 0");
  EXPECT_EQ(error_of(head + "model = \"lwlr\"\nsigma = inf\n"),
            "7: module[0].sigma: expected a finite number, got inf");  // the reader's own check
  EXPECT_EQ(error_of(head + "k = 10\n"),
            "6: module[0].k: applies to model = \"lwlr\" only; this module's model is \"nn\"");
  EXPECT_EQ(error_of(head + "model = \"nn\"\nsigma = 0.1\n"),
            "7: module[0].sigma: applies to model = \"lwlr\" only; this module's model is \"nn\"");
  EXPECT_EQ(error_of(head + "model = \"lwlr\"\nk = 2.5\n").substr(0, 14), "7: module[0].k");
}

}  // namespace
}  // namespace tooluse::learning
