#include "core/plant/structure_loader.hpp"

#include "tests/plant/urdf_fixture.hpp"

#include <gtest/gtest.h>

namespace avcosim::plant {
namespace {

using test::shippedStructure;

TEST(LoadStructure, RobustStudy) {
    const auto s = loadStructure(shippedStructure("robust_study"));
    EXPECT_EQ(s.name, "robust_study");
    EXPECT_EQ(s.ground, "wall");
    ASSERT_EQ(s.carts.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_EQ(s.carts[i].name, "cart" + std::to_string(i + 1));
        EXPECT_EQ(s.carts[i].mass, 1.0);
    }
    ASSERT_EQ(s.springs.size(), 4u);
    EXPECT_EQ(s.springs[0].from, "wall");
    EXPECT_EQ(s.springs[3].to, "wall");
    for (const auto& spring : s.springs) {
        EXPECT_EQ(spring.stiffness, 2.0);
        EXPECT_EQ(spring.damping, 0.01);
        EXPECT_EQ(spring.cubicStiffness, 0.0);
    }
    EXPECT_EQ(s.actuator.cart, "cart3");
    EXPECT_EQ(s.actuator.gain, 50.0);
    EXPECT_EQ(s.actuator.pole, 50.0);
    EXPECT_EQ(s.disturbanceCart, "cart1");
    ASSERT_EQ(s.accelerometers.size(), 3u);
    EXPECT_EQ(s.accelerometers[1].name, "am2");
    EXPECT_EQ(s.accelerometers[1].cart, "cart2");
    EXPECT_TRUE(s.isLinear());
}

TEST(LoadStructure, AdaptiveStudy) {
    const auto s = loadStructure(shippedStructure("adaptive_study"));
    for (const auto& c : s.carts) EXPECT_EQ(c.mass, 0.1);
    for (const auto& spring : s.springs) {
        EXPECT_EQ(spring.stiffness, 5000.0);
        EXPECT_EQ(spring.damping, 1.0);
    }
    EXPECT_EQ(s.actuator.gain, 100.0);
    EXPECT_EQ(s.actuator.pole, 80.0);
    EXPECT_EQ(s.actuator.cart, "cart3");
    EXPECT_EQ(s.disturbanceCart, "cart1");
}

using LoadStructureErrors = test::UrdfVariants;

// The message must start with the file and contain the given words.
void expectError(const std::filesystem::path& file, const std::string& words) {
    try {
        loadStructure(file);
        ADD_FAILURE() << "no error for " << words;
    } catch (const StructureError& e) {
        const std::string message = e.what();
        EXPECT_EQ(message.rfind(file.string(), 0), 0u) << message;
        EXPECT_NE(message.find(words), std::string::npos) << message;
    }
}

TEST_F(LoadStructureErrors, MissingFile) { expectError("/nonexistent/structure.urdf", "no such URDF file"); }

TEST_F(LoadStructureErrors, MalformedXml) { expectError(variant("</robot>", "</robt>"), "malformed XML"); }

TEST_F(LoadStructureErrors, MissingMass) {
    expectError(variant(R"(<mass value="1"/>)", ""), "cart1' has an <inertial> without <mass");
    expectError(variant(R"(<link name="cart2">
    <inertial>
      <mass value="1"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>)", R"(<link name="cart2"/>)"), "link 'cart2' has no <inertial><mass");
}

TEST_F(LoadStructureErrors, NonNumericMass) { expectError(variant(R"(<mass value="1"/>)", R"(<mass value="heavy"/>)"), "not a finite number"); }

TEST_F(LoadStructureErrors, NegativeValues) {
    expectError(variant(R"(<mass value="1"/>)", R"(<mass value="-1"/>)"), "mass of cart1");
    expectError(variant(R"(to="cart1" k="2")", R"(to="cart1" k="-2")"), "stiffness k must be finite and >= 0");
    expectError(variant(R"(to="cart1" k="2" b="0.01")", R"(to="cart1" k="2" b="-0.01")"), "damping b");
    expectError(variant(R"(pole="50")", R"(pole="-50")"), "actuator pole");
    expectError(variant(R"(gain="50")", R"(gain="-50")"), "actuator gain");
}

TEST_F(LoadStructureErrors, UnknownCartNames) {
    expectError(variant(R"(<actuator cart="cart3")", R"(<actuator cart="cart9")"), "unknown cart 'cart9'");
    expectError(variant(R"(<spring from="cart1")", R"(<spring from="cartx")"), "unknown cart 'cartx'");
    expectError(variant(R"(<disturbance cart="cart1"/>)", R"(<disturbance cart="wall"/>)"), "unknown cart 'wall'");
}

TEST_F(LoadStructureErrors, ExtensionMistakes) {
    expectError(variant("<avcosim:structure ground=\"wall\">", "<avcosim:structur>"), "malformed XML");
    expectError(variant(R"(k="2" b="0.01"/>)", R"(stiffness="2" b="0.01"/>)"), "unknown attribute 'stiffness'");
    expectError(variant(R"(<disturbance cart="cart1"/>)", ""), "has no <disturbance>");
    expectError(variant(R"(<disturbance cart="cart1"/>)", R"(<damper cart="cart1"/>)"), "<damper> on line");
    expectError(variant(R"(ground="wall")", R"(ground="cart1")"), "not the URDF's root link");
}

TEST_F(LoadStructureErrors, NoExtensionAtAll) {
    auto text = test::readFile(shippedStructure("robust_study"));
    text.erase(text.find("<avcosim:structure"), text.find("</avcosim:structure>") + 20 - text.find("<avcosim:structure"));
    expectError(write(text), "no <avcosim:structure> element");
}

TEST_F(LoadStructureErrors, CartsMustSlide) {
    expectError(variant(R"(<joint name="slide2" type="prismatic">)", R"(<joint name="slide2" type="fixed">)"),
                "cart 'cart2' must hang on a prismatic joint");
    expectError(variant(R"(<axis xyz="1 0 0"/>)", R"(<axis xyz="0 1 0"/>)"), "another axis");
}

TEST_F(LoadStructureErrors, InvalidUrdfStructure) {
    // A joint to a link that does not exist: urdfdom cannot build the tree.
    expectError(variant(R"(<child link="cart1"/>)", R"(<child link="cart7"/>)"), "not a valid URDF");
}

}  // namespace
}  // namespace avcosim::plant
