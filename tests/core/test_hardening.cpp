// The shared input-hardening mechanisms: UTF-8 checks, file reading, JSON numbers and
// ranges, work limits, worker threads, the output check.
#include "common/limits.h"
#include "common/output.h"
#include "common/text.h"
#include "common/threads.h"
#include "io/files.h"
#include "io/json.h"

#include <gtest/gtest.h>

#include "scratch_folder.h"

#include <atomic>
#include <filesystem>
#include <fstream>
#include <limits>

#include <sys/stat.h>
#include <unistd.h>

using namespace verstak;

namespace {

/// The message of the InputError `body` throws ("" if none).
template <typename Body>
std::string inputError(Body&& body)
{
    try
    {
        body();
    }
    catch (const InputError& e)
    {
        return e.what();
    }
    return {};
}

std::filesystem::path scratch(const std::string& name)
{
    return verstak::test::scratchPath(name);
}

} // namespace

TEST(Text, Utf8Validation)
{
    EXPECT_TRUE(isValidUtf8(""));
    EXPECT_TRUE(isValidUtf8("plain ASCII"));
    EXPECT_TRUE(isValidUtf8("Ступень 1 — µW/nm, 𝔸"));
    EXPECT_FALSE(isValidUtf8("\xff\xfe"));
    EXPECT_FALSE(isValidUtf8("\xc0\xaf"));         // overlong '/'
    EXPECT_FALSE(isValidUtf8("\xed\xa0\x80"));     // surrogate U+D800
    EXPECT_FALSE(isValidUtf8("\xf4\x90\x80\x80")); // above U+10FFFF
    EXPECT_FALSE(isValidUtf8("ab\xe2\x82"));       // truncated sequence
    EXPECT_EQ(firstInvalidUtf8("ab\xe2\x82"), 2u);
    const std::string message = inputError([] { requireUtf8("name\xff", "--set name"); });
    EXPECT_NE(message.find("--set name: not UTF-8 text (byte 5 is 0xFF)"), std::string::npos) << message;
    EXPECT_TRUE(isValidUtf8(message));
}

TEST(Text, ClipForMessageIsShortValidAndOneLine)
{
    EXPECT_EQ(clipForMessage("short"), "short");
    const std::string clipped = clipForMessage(std::string(1'000'000, 'x'));
    EXPECT_EQ(clipped, std::string(80, 'x') + "… (1000000 bytes)");
    EXPECT_EQ(clipForMessage("a\nb\tc\x01"), "a\\nb\\tc\\x01");
    EXPECT_EQ(clipForMessage("\xff"), "\xEF\xBF\xBD");
    // Cut between characters, never inside one: 100 Cyrillic letters → 10 of them.
    std::string cyrillic;
    for (int i = 0; i < 100; ++i)
        cyrillic += "ж";
    const std::string ten = clipForMessage(cyrillic, 10);
    EXPECT_TRUE(isValidUtf8(ten));
    EXPECT_EQ(ten.rfind(std::string(20, ' '), 0), std::string::npos);
    EXPECT_EQ(ten.substr(0, 20), cyrillic.substr(0, 20));
    EXPECT_EQ(latin1ToUtf8("\xb5W"), "µW");
    EXPECT_EQ(toValidUtf8("a\xffz"), "a\xEF\xBF\xBDz");
}

TEST(Files, ReadsRegularFilesByTheirBytes)
{
    const auto path = scratch("sp\xff.csv"); // a name that is not UTF-8
    std::ofstream(path, std::ios::binary) << "380,1\n";
    EXPECT_EQ(readInputFile(path.string(), 100, "spectrum"), "380,1\n");
    std::filesystem::remove(path);
}

TEST(Files, RefusesWhatIsNotASmallRegularFile)
{
    const std::string missing = inputError([] { readInputFile("/nonexistent/x.json", 100, "study"); });
    EXPECT_EQ(missing, "/nonexistent/x.json: no such file (the study)");
    EXPECT_NE(inputError([] { readInputFile("/tmp", 100, "study"); }).find("/tmp: the study is a directory"),
              std::string::npos);
    EXPECT_NE(inputError([] { readInputFile("/dev/zero", kMaxStudyBytes, "study"); }).find("a character device"),
              std::string::npos);
    EXPECT_NE(inputError([] { readInputFile("/dev/null", kMaxStudyBytes, "study"); }).find("a character device"),
              std::string::npos);
    // A FIFO without a writer: refused at once, not waited on.
    const auto fifo = scratch("fifo");
    std::filesystem::remove(fifo);
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    EXPECT_NE(inputError([&] { readInputFile(fifo.string(), 100, "study"); }).find("a pipe (FIFO)"), std::string::npos);
    std::filesystem::remove(fifo);
    const auto big = scratch("big.csv");
    std::ofstream(big, std::ios::binary) << std::string(2048, 'x');
    const std::string tooBig = inputError([&] { readInputFile(big.string(), 1024, "spectrum"); });
    EXPECT_NE(tooBig.find("the spectrum is 2.0 KiB, more than the 1.0 KiB this program reads"), std::string::npos)
        << tooBig;
    std::filesystem::remove(big);
}

TEST(Json, NumberOverflowNamesLineColumnAndField)
{
    // Issue 13, defect 3: 1e400 and 10⁵ digits were an out_of_range with the library's text.
    const std::string text = "{\n  \"a\": 1,\n  \"horizon_s\": 1e400\n}";
    EXPECT_EQ(inputError([&] { parseJson(text, "study.json"); }),
              "study.json:3:16: horizon_s: number out of range: 1e400");
    const std::string digits = "{\"plant\": {\"x\": [1, " + std::string(100000, '9') + "]}}";
    const std::string message = inputError([&] { parseJson(digits, "s.json"); });
    EXPECT_EQ(message.rfind("s.json:1:21: plant.x[1]: number out of range: 9999", 0), 0u) << message;
    EXPECT_LT(message.size(), 200u);
    EXPECT_NE(inputError([] { parseJson("[-1e400]", "s.json"); }).find("s.json:1:2: [0]: number out of range"),
              std::string::npos);
}

TEST(Json, SyntaxErrorsAreLocatedAndShort)
{
    const std::string message = inputError([] { parseJson("{\"name\": \"" + std::string(100000, 'x'), "s.json"); });
    EXPECT_EQ(message.rfind("s.json:1:", 0), 0u) << message;
    EXPECT_NE(message.find("name: invalid JSON: syntax error"), std::string::npos) << message;
    EXPECT_LT(message.size(), 300u);
    const std::string bad = inputError([] { parseJson("{\"name\": \"\xff\"}", "s.json"); });
    EXPECT_NE(bad.find("ill-formed UTF-8"), std::string::npos) << bad;
    EXPECT_TRUE(isValidUtf8(bad));
    EXPECT_EQ(inputError([] { parseJson("{\"a\":\n[1, 2,]}", "s.json"); }).rfind("s.json:2:7: a[2]: invalid JSON", 0), 0u);
}

TEST(Json, DeepNestingIsRefused)
{
    const std::string deep = "{\"x\": " + std::string(100000, '[') + std::string(100000, ']') + "}";
    const std::string message = inputError([&] { parseJson(deep, "s.json"); });
    EXPECT_NE(message.find("nested deeper than 200 levels"), std::string::npos) << message;
    EXPECT_EQ(message.rfind("s.json:1:206:", 0), 0u) << message;
    EXPECT_NO_THROW(parseJson(std::string(150, '[') + std::string(150, ']'), "s.json"));
}

TEST(Json, IntegersAreReadExactly)
{
    // 2⁶⁴ − 1 used to be read as −1.
    const Json big = parseJson("{\"n\": 18446744073709551615, \"m\": 3e0, \"f\": 2.5, \"neg\": -7}", "s.json");
    const JsonField root = JsonField::root(big, "s.json");
    EXPECT_EQ(inputError([&] { root["n"].integer(); }),
              "s.json: n: expected -2000000000…2000000000, found 18446744073709551615");
    EXPECT_EQ(inputError([&] { root["n"].integerIn(1, 64); }), "s.json: n: expected 1…64, found 18446744073709551615");
    EXPECT_EQ(root["m"].integerIn(1, 64), 3);
    EXPECT_EQ(inputError([&] { root["f"].integerIn(1, 64); }), "s.json: f: expected an integer in 1…64, found 2.5");
    EXPECT_EQ(inputError([&] { root["neg"].integerIn(0, 10); }), "s.json: neg: expected 0…10, found -7");
    EXPECT_EQ(root.integerInOr("absent", 1, 5, 4), 4);
}

TEST(Json, NumberInNamesTheRange)
{
    const Json j = parseJson("{\"ports\": 30000, \"dt\": 1e-6, \"name\": \"x\"}", "t.json");
    const JsonField root = JsonField::root(j, "t.json");
    EXPECT_EQ(inputError([&] { root["ports"].numberIn(1, 64); }), "t.json: ports: expected 1…64, found 30000");
    EXPECT_EQ(inputError([&] { root["dt"].numberIn(0.01, 60); }), "t.json: dt: expected 0.01…60, found 9.9999999999999995e-07");
    EXPECT_DOUBLE_EQ(root["dt"].numberIn(0, 1), 1e-6);
    EXPECT_EQ(inputError([&] { root["name"].numberIn(0, 1); }), "t.json: name: expected a number, found string");
    EXPECT_DOUBLE_EQ(root.numberInOr("absent", 0, 1, 0.5), 0.5);
}

TEST(Json, SetOverridesCheckUtf8AndRange)
{
    Json study = parseJson("{\"name\": \"a\", \"x\": 1}", "s.json");
    // Issue 13, defect 1: a non-UTF-8 --set value aborted in the JSON writer.
    EXPECT_NE(inputError([&] { applyOverride(study, "name=\xff\xfe"); }).find("--set name: not UTF-8 text"),
              std::string::npos);
    EXPECT_NE(inputError([&] { applyOverride(study, "x=1e400"); }).find("--set x:1:1: number out of range: 1e400"),
              std::string::npos);
    applyOverride(study, "name=[1,2");
    EXPECT_EQ(study["name"], "[1,2");
    applyOverride(study, "x=[1, 2]");
    EXPECT_EQ(study["x"], Json::parse("[1, 2]"));
    const std::string longKey = inputError([&] { applyOverride(study, std::string(100000, 'k') + ".y=1"); });
    EXPECT_LT(longKey.size(), 300u) << longKey;
}

TEST(Limits, CheckWorkNamesFieldEstimateAndHowToLiftIt)
{
    EXPECT_NO_THROW(checkWork(1e6, 1e9, "ports", "steps", false));
    const std::string message = inputError([] { checkWork(7.1e9, kMemoryLimitBytes, "clusters[0].ports", "bytes of memory", false); });
    EXPECT_EQ(message.rfind("clusters[0].ports: the run would need about 6.6 GiB of memory, more than the limit of 2.0 GiB; ",
                            0),
              0u)
        << message;
    EXPECT_NE(message.find("--allow-large"), std::string::npos);
    EXPECT_NO_THROW(checkWork(7.1e9, kMemoryLimitBytes, "ports", "bytes of memory", true));
    EXPECT_THROW(checkWork(std::numeric_limits<double>::infinity(), 1e9, "duration_s", "steps", true), InputError);
    EXPECT_THROW(checkWork(std::numeric_limits<double>::quiet_NaN(), 1e9, "duration_s", "steps", true), InputError);
}

TEST(Threads, AllRunAndTheCountIsCapped)
{
    std::atomic<int> sum{0};
    runOnThreads(4, [&](int t) { sum += t + 1; });
    EXPECT_EQ(sum.load(), 1 + 2 + 3 + 4);
    EXPECT_EQ(resolveThreadCount(100000), kMaxThreads);
    EXPECT_GE(resolveThreadCount(0), 1);
    EXPECT_EQ(resolveThreadCount(3), 3);
}

TEST(Output, NonFiniteValuesAndBadTextAreFound)
{
    RunOutput out;
    out.result = {{"a", 1.0}, {"b", nullptr}, {"c", {{"d", {1.0, 2.0}}}}};
    EXPECT_EQ(findInvalidOutput(out), "") << "an explicit null means 'not defined' and is fine";
    out.result["c"]["d"][1] = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(findInvalidOutput(out), "result.json: c.d[1] is NaN");
    out.result["c"]["d"][1] = 2.0;
    out.result["e"] = std::string("\xff");
    EXPECT_NE(findInvalidOutput(out).find("result.json: e is not UTF-8"), std::string::npos);
    out.result.erase("e");
    Figure figure;
    figure.id = "x_t";
    Series u;
    u.name = "u";
    u.x = {0, 1};
    u.y = {0, std::numeric_limits<double>::infinity()};
    figure.series.push_back(u);
    out.figures.push_back(figure);
    EXPECT_EQ(findInvalidOutput(out), "figure 'x_t', series 'u': y[1] is +infinity");
    out.figures.clear();
    Table table;
    table.id = "summary";
    table.columns = {"name", "value"};
    table.rows = {{"J", "1.5"}, {"H", "-nan"}};
    out.tables.push_back(table);
    EXPECT_EQ(findInvalidOutput(out), "table 'summary', row 2, column 'value' is -nan");
    out.tables[0].rows[1][1] = "n/a";
    EXPECT_EQ(findInvalidOutput(out), "");
}
