#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "core/properties.h"
#include "core/strutil.h"

using namespace lucent;

TEST(PropertyTest, FloatIsRangeCheckedAndRoundTripsExactly) {
    FloatProperty p("rate", "Rate", "", 1.0f, 0.01f, 64.0f);
    EXPECT_THROW(p.set(100.0f), ValueError);
    EXPECT_THROW(p.set(NAN), ValueError);
    EXPECT_THROW(p.fromString("abc"), ValueError);
    EXPECT_THROW(p.fromString("1.5x"), ValueError);
    EXPECT_THROW(p.fromString("inf"), ValueError);
    EXPECT_EQ(p.get(), 1.0f);
    for (float v : {0.1f, 1.0f / 3.0f, 63.99999f, 0.01f}) {
        p.set(v);
        FloatProperty q("rate", "Rate", "", 1.0f, 0.01f, 64.0f);
        q.fromString(p.toString());
        EXPECT_EQ(q.get(), v) << p.toString();
    }
    try {
        p.fromString("100");
    } catch (const ValueError& e) {
        EXPECT_NE(std::string(e.what()).find("[0.01, 64]"), std::string::npos) << e.what();
    }
}

TEST(PropertyTest, IntBoolOptionColor) {
    IntProperty i("n", "N", "", 5, 1, 10);
    EXPECT_THROW(i.fromString("11"), ValueError);
    EXPECT_THROW(i.fromString("2.5"), ValueError);
    i.fromString("+7");
    EXPECT_EQ(i.get(), 7);

    BoolProperty b("b", "B", "", false);
    b.fromString("true");
    EXPECT_TRUE(b.get());
    EXPECT_THROW(b.fromString("maybe"), ValueError);

    OptionProperty o("o", "O", "", {{"a", "A"}, {"b", "B"}}, "a");
    EXPECT_THROW(o.set("c"), ValueError);
    try {
        o.set("c");
    } catch (const ValueError& e) {
        EXPECT_NE(std::string(e.what()).find("one of: a, b"), std::string::npos);
    }
    o.set("b");
    EXPECT_EQ(o.selectedIndex(), 1);

    ColorProperty c("c", "C", "", {0, 0, 0, 1});
    c.fromString("#ff000080");
    EXPECT_FLOAT_EQ(c.get().r, 1.0f);
    EXPECT_FLOAT_EQ(c.get().a, 128.0f / 255.0f);
    c.fromString("0.5 0.25 0");
    EXPECT_EQ(c.get(), glm::vec4(0.5f, 0.25f, 0.0f, 1.0f));
    EXPECT_THROW(c.fromString("2 0 0"), ValueError);
    EXPECT_THROW(c.fromString("1 0"), ValueError);
}

TEST(PropertyTest, CameraAndLightRoundTripAndValidate) {
    CameraProperty cam("camera", "Camera", "", Camera{});
    Camera c;
    c.eye = {0.1f, 2.0f / 3.0f, 5.0f};
    c.fovy = 45.5f;
    c.projection = Camera::Projection::Orthographic;
    cam.set(c);
    CameraProperty cam2("camera", "Camera", "", Camera{});
    cam2.fromString(cam.toString());
    EXPECT_EQ(cam2.get(), c);
    EXPECT_THROW(cam.fromString("eye=0 0 0;center=0 0 0"), ValueError);  // coincide
    EXPECT_THROW(cam.fromString("eye=0 0 5;up=0 0 1"), ValueError);      // up parallel
    EXPECT_THROW(cam.fromString("fovy=180"), ValueError);
    EXPECT_THROW(cam.fromString("zoom=2"), ValueError);  // unknown key
    try {
        cam.fromString("eye=0 0 0;center=0 0 0");
    } catch (const ValueError& e) {
        std::string m = e.what();
        EXPECT_EQ(m.find("property"), m.rfind("property")) << "named once: " << m;
    }
    // Omitted keys keep the current value.
    cam.fromString("fovy=20");
    EXPECT_EQ(cam.get().eye, c.eye);
    EXPECT_EQ(cam.get().fovy, 20.0f);

    LightProperty light("light", "Light", "", Light{});
    EXPECT_THROW(light.fromString("attenuation=0 0 0"), ValueError);
    try {
        light.fromString("attenuation=0 0 0");
    } catch (const ValueError& e) {
        EXPECT_NE(std::string(e.what()).find("divide by zero"), std::string::npos);
    }
    light.fromString("type=directional;position=0 1 0;attenuation=1 0.5 0.25");
    LightProperty light2("light", "Light", "", Light{});
    light2.fromString(light.toString());
    EXPECT_EQ(light2.get(), light.get());
}

TEST(PropertyTest, TransferFunctionKeysSortAndInterpolate) {
    TransferFunctionProperty p("tf", "TF", "", TransferFunction{});
    p.fromString("1 1 1 1 1; 0 0 0 0 0; 0.5 1 0 0 0.5");
    const auto& keys = p.get().keys();
    ASSERT_EQ(keys.size(), 3u);
    EXPECT_EQ(keys[1].x, 0.5f);
    glm::dvec4 s = p.get().sample(0.25);
    EXPECT_NEAR(s.r, 0.5, 1e-7);
    EXPECT_NEAR(s.a, 0.25, 1e-7);
    EXPECT_EQ(p.get().sample(-1.0), glm::dvec4(0.0));
    EXPECT_THROW(p.fromString(""), ValueError);
    EXPECT_THROW(p.fromString("0.5 2 0 0 1"), ValueError);
    EXPECT_THROW(p.fromString("0.5 1 0 0"), ValueError);
    TransferFunctionProperty q("tf", "TF", "", TransferFunction{});
    q.fromString(p.toString());
    EXPECT_EQ(q.get(), p.get());
}

TEST(PropertyTest, ObserversAndNoNotificationWithoutChange) {
    FloatProperty p("v", "V", "", 1.0f, 0.0f, 2.0f);
    int calls = 0;
    int h = p.addObserver([&](Property&) { ++calls; });
    p.set(1.0f);
    EXPECT_EQ(calls, 0);
    p.set(1.5f);
    EXPECT_EQ(calls, 1);
    p.removeObserver(h);
    p.set(0.5f);
    EXPECT_EQ(calls, 1);
}

TEST(StrUtilTest, ShortestFormattingRoundTrips) {
    for (double v : {0.1, 1.0 / 3.0, 1e-300, 123456789.123, -0.0}) {
        EXPECT_EQ(parseDouble(formatDouble(v), "x"), v);
    }
    EXPECT_EQ(formatFloat(0.1f), "0.1");
    EXPECT_EQ(formatFloat(2.0f), "2");
}
