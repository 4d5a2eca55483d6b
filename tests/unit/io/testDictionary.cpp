// Tests of sph::io::Dictionary: OpenFOAM syntax, typed look-up, and that every error is a
// sph::FatalError naming the right file, line and key.
#define BOOST_TEST_MODULE testDictionary
#include <boost/test/unit_test.hpp>

#include "sph/io/Dictionary.hpp"

#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using sph::FatalError;
using sph::io::Dictionary;
using sph::io::Token;

namespace
{

// The FatalError thrown by f (the test fails if f throws nothing or something else).
FatalError fatalFrom(const std::function<void()>& f)
{
    try
    {
        f();
    }
    catch (const FatalError& e)
    {
        return e;
    }
    BOOST_FAIL("expected a sph::FatalError, none was thrown");
    throw std::logic_error("unreachable");
}

FatalError parseError(const std::string& text, const std::string& file = "case/system/dict")
{
    return fatalFrom([&] { Dictionary::fromString(text, file); });
}

bool contains(const std::string& text, const std::string& part)
{
    return text.find(part) != std::string::npos;
}

#define CHECK_WHAT(error, part) \
    BOOST_CHECK_MESSAGE(contains((error).what(), part), \
                        "what() lacks \"" << (part) << "\":\n" << (error).what())

#define CHECK_LOCATION(error, expectedFile, expectedLine, expectedKey) \
    do \
    { \
        BOOST_CHECK_EQUAL((error).file(), expectedFile); \
        BOOST_CHECK_EQUAL((error).line(), expectedLine); \
        BOOST_CHECK_EQUAL((error).key(), expectedKey); \
    } while (false)

// A fresh folder under the system temp dir, removed at the end of the test.
struct TempDir
{
    fs::path path;

    TempDir()
    {
        std::random_device rd;
        path = fs::temp_directory_path()
               / ("sphDictionaryTest-" + std::to_string(rd()) + "-" + std::to_string(rd()));
        fs::create_directories(path);
    }
    ~TempDir()
    {
        std::error_code ec;
        fs::remove_all(path, ec);
    }
};

void writeFile(const fs::path& path, const std::string& text)
{
    fs::create_directories(path.parent_path());
    std::ofstream out(path, std::ios::binary);
    out << text;
}

const std::string controlDict = R"(/*------------------------*- C++ -*-------------------------*\
  =========                 |
  \\      /  sphSuite       |
\*---------------------------------------------------------------------------*/
FoamFile
{
    version     2.0;
    format      ascii;
    class       dictionary;
    location    "system";
    object      controlDict;
}
// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

application     poiseuilleSPH;
startFrom       latestTime;
startTime       0;
stopAt          endTime;
endTime         2.5;
deltaT          1e-5;
writeControl    runTime;
writeInterval   100;
writePrecision  -6;
maxSteps        1e6;
runTimeModifiable yes;
adjustTimeStep  off;
maxCo           0.25;
title           "Poiseuille flow; Re = 0.0125 // not a comment";

// ************************************************************************* //
)";

} // namespace

// ---- valid input ----------------------------------------------------------------------------

BOOST_AUTO_TEST_CASE(controlDictTypedValues)
{
    const Dictionary d = Dictionary::fromString(controlDict, "case/system/controlDict");
    BOOST_TEST(d.fileName() == "case/system/controlDict");
    BOOST_TEST(d.name() == "");
    BOOST_TEST(!d.found("FoamFile"));
    const std::vector<std::string> keys = d.keys();
    BOOST_REQUIRE_EQUAL(keys.size(), 14u);
    BOOST_TEST(keys.front() == "application");
    BOOST_TEST(keys.back() == "title");
    BOOST_TEST(d.lineOf("application") == 15);
    BOOST_TEST(d.lineOf("title") == 28);
    BOOST_TEST(d.lineOf("nothing") == 0);

    BOOST_TEST(d.get<std::string>("application") == "poiseuilleSPH");
    BOOST_TEST(d.getWord("startFrom", {"startTime", "latestTime"}) == "latestTime");
    BOOST_TEST(d.get<double>("startTime") == 0.0);
    BOOST_TEST(d.get<double>("endTime") == 2.5);
    BOOST_TEST(d.get<double>("deltaT") == 1e-5);
    BOOST_TEST(d.get<int>("writeInterval") == 100);
    BOOST_TEST(d.get<int>("writePrecision") == -6);
    BOOST_TEST(d.get<long>("maxSteps") == 1000000L);
    BOOST_TEST(d.get<bool>("runTimeModifiable") == true);
    BOOST_TEST(d.get<bool>("adjustTimeStep") == false);
    BOOST_TEST(d.getInRange("maxCo", 0.0, 1.0) == 0.25);
    BOOST_TEST(d.get<std::string>("title") == "Poiseuille flow; Re = 0.0125 // not a comment");
    BOOST_TEST(d.getOrDefault<double>("writeTime", 7.0) == 7.0);
    BOOST_TEST(d.getOrDefault<int>("writeInterval", 1) == 100);
    BOOST_TEST(d.getOrDefault<std::string>("missing", "x") == "x");
    d.allowKeys(keys);  // all present keys allowed: no error
}

BOOST_AUTO_TEST_CASE(transportPropertiesAndSwitches)
{
    const std::string text = "transportModel  Newtonian;\n"
                             "nu              [0 2 -1 0 0 0 0] 1e-06;\n"
                             "c0              c0 [0 1 -1 0 0 0 0] 15.0;\n"
                             "rho0            +1000;\n"
                             "p0              0;\n"
                             "bodyForce       (2.5e-4 0);\n"
                             "g               [0 1 -2 0 0 0 0] (0 0 -9.81);\n"
                             "a yes; b no; c true; d false; e on; f off; g1 y; h n;\n";
    const Dictionary d = Dictionary::fromString(text, "case/constant/transportProperties");
    BOOST_TEST(d.get<std::string>("transportModel") == "Newtonian");
    BOOST_TEST(d.get<double>("nu") == 1e-6);
    BOOST_TEST(d.getPositive("c0") == 15.0);
    BOOST_TEST(d.getPositive("rho0") == 1000.0);
    BOOST_TEST(d.getNonNegative("p0") == 0.0);
    const sph::Vec<2> f = d.get<sph::Vec<2>>("bodyForce");
    BOOST_TEST(f[0] == 2.5e-4);
    BOOST_TEST(f[1] == 0.0);
    BOOST_TEST(d.get<sph::Vec<3>>("g")[2] == -9.81);
    const std::vector<bool> expected = {true, false, true, false, true, false, true, false};
    const std::vector<std::string> names = {"a", "b", "c", "d", "e", "f", "g1", "h"};
    for (std::size_t i = 0; i < names.size(); ++i)
        BOOST_TEST(d.get<bool>(names[i]) == expected[i], "switch " << names[i]);
}

BOOST_AUTO_TEST_CASE(commentsInAllPositions)
{
    const std::string text = "// leading comment\n"
                             "/* block\n"
                             "   over lines { ( ; */ a /* before value */ 1 /* after */ ; // tail\n"
                             "b// glued\n"
                             "  2;\n"
                             "list ( 1 // inside a list\n"
                             "       /* here too */ 2 3 );\n"
                             "sub /* before brace */ { /* inside */ c 3; // end\n"
                             "} /* after brace */\n"
                             "path a/b/c; // a slash inside a word is not a comment\n"
                             "s \"/* not a comment */\";\n"
                             "// last line without newline";
    const Dictionary d = Dictionary::fromString(text, "comments");
    BOOST_TEST(d.get<int>("a") == 1);
    BOOST_TEST(d.lineOf("a") == 3);
    BOOST_TEST(d.get<int>("b") == 2);
    BOOST_TEST(d.get<std::vector<double>>("list") == std::vector<double>({1, 2, 3}));
    BOOST_TEST(d.subDict("sub").get<int>("c") == 3);
    BOOST_TEST(d.get<std::string>("path") == "a/b/c");
    BOOST_TEST(d.get<std::string>("s") == "/* not a comment */");
    BOOST_TEST(d.keys() == std::vector<std::string>({"a", "b", "list", "sub", "path", "s"}));
}

BOOST_AUTO_TEST_CASE(nestedSubDictionaries)
{
    const std::string text = "geometry\n"
                             "{\n"
                             "    width 2;\n"
                             "    box { min (0 0); max (1 2); }\n"
                             "}\n"
                             "scalar 1;\n";
    const Dictionary d = Dictionary::fromString(text, "case/system/sphDict");
    BOOST_TEST(d.isDict("geometry"));
    BOOST_TEST(!d.isDict("scalar"));
    BOOST_TEST(!d.isDict("none"));
    const Dictionary& g = d.subDict("geometry");
    BOOST_TEST(g.name() == "geometry");
    BOOST_TEST(g.line() == 1);
    BOOST_TEST(g.fileName() == "case/system/sphDict");
    BOOST_TEST(g.keys() == std::vector<std::string>({"width", "box"}));
    const Dictionary& box = g.subDict("box");
    BOOST_TEST(box.name() == "geometry.box");
    BOOST_TEST(box.line() == 4);
    BOOST_TEST(box.get<sph::Vec<2>>("max")[1] == 2.0);
    BOOST_TEST(box.lineOf("min") == 4);

    // Copies are independent and keep names.
    Dictionary copy = g;
    BOOST_TEST(copy.subDict("box").name() == "geometry.box");
    copy = copy.subDict("box");  // assignment from a part of itself
    BOOST_TEST(copy.get<sph::Vec<2>>("min")[0] == 0.0);
    Dictionary moved = std::move(copy);
    BOOST_TEST(moved.found("max"));
}

BOOST_AUTO_TEST_CASE(vectorsAndNestedLists)
{
    const std::string text = "v2 (1 -2.5);\n"
                             "v3 (1e-3 0 3);\n"
                             "points ((0 0) (1 1) (2 0.5));\n"
                             "points3\n"
                             "(\n"
                             "    (0 0 0)\n"
                             "    (1 1 1)\n"
                             ");\n"
                             "sized 3(1 2 3);\n"
                             "empty ();\n"
                             "names (alpha \"two words\" gamma);\n";
    const Dictionary d = Dictionary::fromString(text, "lists");
    const sph::Vec<2> v2 = d.get<sph::Vec<2>>("v2");
    BOOST_TEST(v2[0] == 1.0);
    BOOST_TEST(v2[1] == -2.5);
    BOOST_TEST(d.get<sph::Vec<3>>("v3")[0] == 1e-3);
    const auto pts = d.get<std::vector<sph::Vec<2>>>("points");
    BOOST_REQUIRE_EQUAL(pts.size(), 3u);
    BOOST_TEST(pts[2][0] == 2.0);
    BOOST_TEST(pts[2][1] == 0.5);
    const auto pts3 = d.get<std::vector<sph::Vec<3>>>("points3");
    BOOST_REQUIRE_EQUAL(pts3.size(), 2u);
    BOOST_TEST(pts3[1][2] == 1.0);
    BOOST_TEST(d.lineOf("points3") == 4);
    BOOST_TEST(d.get<std::vector<double>>("sized") == std::vector<double>({1, 2, 3}));
    BOOST_TEST(d.get<std::vector<double>>("empty").empty());
    BOOST_TEST(d.get<std::vector<std::string>>("names")
               == std::vector<std::string>({"alpha", "two words", "gamma"}));

    const std::vector<Token>& t = d.tokens("points");
    BOOST_REQUIRE_EQUAL(t.size(), 14u);
    BOOST_TEST((t[0].kind == Token::Kind::Punctuation && t[0].text == "("));
    BOOST_TEST((t[2].kind == Token::Kind::Word && t[2].text == "0"));
    BOOST_TEST(t[13].text == ")");
    BOOST_TEST(t[12].text == ")");
    BOOST_TEST((d.tokens("names")[2].kind == Token::Kind::String));
    BOOST_TEST(d.tokens("points3")[2].line == 6);
}

BOOST_AUTO_TEST_CASE(macros)
{
    const std::string text = "dx 0.01;\n"
                             "h $dx;\n"
                             "box (0 $dx);\n"
                             "scheme wendland;\n"
                             "inner\n"
                             "{\n"
                             "    dx 0.5;\n"
                             "    local $dx;\n"          // nearest scope wins
                             "    parentScheme $scheme;\n"  // found in the enclosing dict
                             "    top $:dx;\n"
                             "    up $..dx;\n"
                             "    deeper { v ($dx ${scheme}); }\n"
                             "}\n"
                             "dotted $inner.dx;\n"
                             "copy $inner;\n"
                             "extended { $inner; extra 1; dx 2; }\n"
                             "old $dx;\n"
                             "dx 3;\n";
    const Dictionary d = Dictionary::fromString(text, "macros");
    BOOST_TEST(d.get<double>("h") == 0.01);
    BOOST_TEST(d.get<sph::Vec<2>>("box")[1] == 0.01);
    BOOST_TEST(d.tokens("box")[2].line == 3);
    const Dictionary& inner = d.subDict("inner");
    BOOST_TEST(inner.get<double>("local") == 0.5);
    BOOST_TEST(inner.get<std::string>("parentScheme") == "wendland");
    BOOST_TEST(inner.get<double>("top") == 0.01);
    BOOST_TEST(inner.get<double>("up") == 0.01);
    const auto v = inner.subDict("deeper").get<std::vector<std::string>>("v");
    BOOST_TEST(v == std::vector<std::string>({"0.5", "wendland"}));
    BOOST_TEST(d.get<double>("dotted") == 0.5);

    const Dictionary& copy = d.subDict("copy");
    BOOST_TEST(copy.name() == "copy");
    BOOST_TEST(copy.line() == 15);
    BOOST_TEST(copy.get<double>("local") == 0.5);
    BOOST_TEST(copy.subDict("deeper").name() == "copy.deeper");

    const Dictionary& ext = d.subDict("extended");
    BOOST_TEST(ext.get<int>("extra") == 1);
    BOOST_TEST(ext.get<int>("dx") == 2);  // later entry overrides the copied one
    BOOST_TEST(ext.get<double>("top") == 0.01);
    BOOST_TEST(ext.subDict("deeper").name() == "extended.deeper");

    // Expansion happens while reading: 'old' keeps the value dx had then.
    BOOST_TEST(d.get<double>("old") == 0.01);
    BOOST_TEST(d.get<int>("dx") == 3);
}

BOOST_AUTO_TEST_CASE(includeFiles)
{
    TempDir tmp;
    writeFile(tmp.path / "case/system/common/defaults",
              "// defaults\n"
              "endTime 1;\n"
              "deltaT 1e-4;\n"
              "solver { tolerance 1e-6; maxIter 10; }\n"
              "#include \"more/nested\"\n");  // relative to common/, not to system/
    writeFile(tmp.path / "case/system/common/more/nested", "nested 7;\n");
    writeFile(tmp.path / "case/system/controlDict",
              "#include \"common/defaults\"\n"
              "endTime 2;\n"
              "solver { tolerance 1e-8; }\n"
              "#includeIfPresent \"notThere\"\n"
              "scaled ($deltaT 1);\n");
    const fs::path file = tmp.path / "case/system/controlDict";
    const Dictionary d = Dictionary::fromFile(file);
    BOOST_TEST(d.fileName() == file.string());
    BOOST_TEST(d.get<double>("endTime") == 2.0);  // overrides the included value
    BOOST_TEST(d.get<double>("deltaT") == 1e-4);
    BOOST_TEST(d.lineOf("deltaT") == 3);          // line in the included file
    BOOST_TEST(d.keys()
               == std::vector<std::string>({"endTime", "deltaT", "solver", "nested", "scaled"}));
    BOOST_TEST(d.get<int>("nested") == 7);
    BOOST_TEST(d.subDict("solver").get<double>("tolerance") == 1e-8);
    BOOST_TEST(d.subDict("solver").get<int>("maxIter") == 10);  // merged, not replaced
    BOOST_TEST(d.get<sph::Vec<2>>("scaled")[0] == 1e-4);
    // Errors about an included entry name the included file.
    const FatalError e = fatalFrom([&] { d.get<bool>("deltaT"); });
    BOOST_TEST(contains(e.file(), "common"));
    BOOST_TEST(e.line() == 3);

    // fromString takes the include base from its fileName.
    const Dictionary s = Dictionary::fromString("#include \"common/defaults\"\n",
                                                (tmp.path / "case/system/x").string());
    BOOST_TEST(s.get<double>("endTime") == 1.0);
}

BOOST_AUTO_TEST_CASE(includeErrors)
{
    TempDir tmp;
    const fs::path main = tmp.path / "main";
    writeFile(main, "a 1;\n#include \"missing/file\"\n");
    FatalError e = fatalFrom([&] { Dictionary::fromFile(main); });
    CHECK_LOCATION(e, main.string(), 2, "#include");
    CHECK_WHAT(e, "missing/file");
    CHECK_WHAT(e, "cannot read included file");

    // A cycle a -> b -> a is refused rather than followed forever.
    writeFile(tmp.path / "a", "x 1;\n#include \"sub/b\"\n");
    writeFile(tmp.path / "sub/b", "y 2;\n\n#include \"../a\"\n");
    e = fatalFrom([&] { Dictionary::fromFile(tmp.path / "a"); });
    CHECK_WHAT(e, "#include cycle");
    CHECK_LOCATION(e, (tmp.path / "sub/b").string(), 3, "#include");

    // A file including itself.
    writeFile(tmp.path / "self", "#include \"self\"\n");
    e = fatalFrom([&] { Dictionary::fromFile(tmp.path / "self"); });
    CHECK_WHAT(e, "cycle");

    // A syntax error inside an included file is located in that file.
    writeFile(tmp.path / "bad", "ok 1;\nbroken (1 2;\n");
    writeFile(tmp.path / "top", "#include \"bad\"\n");
    e = fatalFrom([&] { Dictionary::fromFile(tmp.path / "top"); });
    CHECK_LOCATION(e, (tmp.path / "bad").string(), 2, "broken");
    CHECK_WHAT(e, "'(' opened at line 2 is never closed");

    // Including a directory or an unsupported directive.
    e = parseError("#include \"\"\n", (tmp.path / "dict").string());
    CHECK_WHAT(e, "directory");
    e = parseError("#calc \"1+1\";\n");
    CHECK_WHAT(e, "unsupported directive '#calc'");
    e = parseError("#include\n");
    CHECK_WHAT(e, "file name");
}

BOOST_AUTO_TEST_CASE(duplicateKeysOverride)
{
    const std::string text = "a 1;\n"
                             "b 2;\n"
                             "a 3;\n"
                             "s { x 1; y 2; }\n"
                             "s { y 5; }\n"
                             "v 1;\n"
                             "v { now a dict; }\n"
                             "r 1;\n"
                             "#remove r\n";
    const Dictionary d = Dictionary::fromString(text, "dups");
    BOOST_TEST(d.get<int>("a") == 3);
    BOOST_TEST(d.lineOf("a") == 3);
    BOOST_TEST(d.keys() == std::vector<std::string>({"a", "b", "s", "v"}));
    BOOST_TEST(d.subDict("s").get<int>("x") == 1);
    BOOST_TEST(d.subDict("s").get<int>("y") == 5);
    BOOST_TEST(d.isDict("v"));
    BOOST_TEST(!d.found("r"));
}

BOOST_AUTO_TEST_CASE(setFromText)
{
    Dictionary d = Dictionary::fromString("nu 1e-6;\nrho0 1000;\n", "transportProperties");
    d.set("nu", "2e-6");
    BOOST_TEST(d.get<double>("nu") == 2e-6);
    BOOST_TEST(d.lineOf("nu") == 0);
    BOOST_TEST(d.keys() == std::vector<std::string>({"nu", "rho0"}));  // replaced in place
    d.set("force", "(1 2);");
    BOOST_TEST(d.get<sph::Vec<2>>("force")[1] == 2.0);
    d.set("rho1", "$rho0");
    BOOST_TEST(d.get<double>("rho1") == 1000.0);
    d.set("solver", "{ tol 1e-3; }");
    BOOST_TEST(d.subDict("solver").get<double>("tol") == 1e-3);
    BOOST_TEST(d.subDict("solver").name() == "solver");

    FatalError e = fatalFrom([&] { d.get<int>("nu"); });
    CHECK_LOCATION(e, "command line", 0, "nu");
    e = fatalFrom([&] { d.set("x", "(1 2"); });
    BOOST_TEST(e.file() == "command line");
    BOOST_TEST(e.key() == "x");
    CHECK_WHAT(e, "never closed");
    e = fatalFrom([&] { d.set("x", "1; 2"); });
    CHECK_WHAT(e, "after the value");
    BOOST_TEST(!d.found("x"));
}

BOOST_AUTO_TEST_CASE(emptyAndHeaderOnlyFiles)
{
    BOOST_TEST(Dictionary::fromString("", "empty").keys().empty());
    BOOST_TEST(Dictionary::fromString("  \n// only a comment\n/* and */\n", "c").keys().empty());
    const std::string header = "FoamFile\n{\n    version 2.0;\n    format ascii;\n}\n";
    BOOST_TEST(Dictionary::fromString(header, "h").keys().empty());
    BOOST_TEST(Dictionary::fromString(";;\n", "semicolons").keys().empty());
    BOOST_TEST(Dictionary().keys().empty());

    TempDir tmp;
    writeFile(tmp.path / "empty", "");
    BOOST_TEST(Dictionary::fromFile(tmp.path / "empty").keys().empty());
}

BOOST_AUTO_TEST_CASE(editDistanceIsLevenshtein)
{
    BOOST_TEST(sph::io::editDistance("", "") == 0);
    BOOST_TEST(sph::io::editDistance("abc", "") == 3);
    BOOST_TEST(sph::io::editDistance("", "ab") == 2);
    BOOST_TEST(sph::io::editDistance("width", "width") == 0);
    BOOST_TEST(sph::io::editDistance("width", "widht") == 2);
    BOOST_TEST(sph::io::editDistance("kitten", "sitting") == 3);
    BOOST_TEST(sph::io::editDistance("flaw", "lawn") == 2);
    BOOST_TEST(sph::io::editDistance("Nu", "nu") == 1);  // case-sensitive
}

// ---- errors ---------------------------------------------------------------------------------

BOOST_AUTO_TEST_CASE(unreadableFile)
{
    TempDir tmp;
    const fs::path missing = tmp.path / "case/constant/transportProperties";
    FatalError e = fatalFrom([&] { Dictionary::fromFile(missing); });
    BOOST_TEST(e.file() == missing.string());
    CHECK_WHAT(e, missing.string());
    CHECK_WHAT(e, "no such file");
    e = fatalFrom([&] { Dictionary::fromFile(tmp.path); });
    CHECK_WHAT(e, "directory");
}

BOOST_AUTO_TEST_CASE(missingSemicolon)
{
    const std::string file = "case/constant/transportProperties";
    FatalError e = parseError("transportModel Newtonian;\nnu 1e-6\nrho0 1000;\n", file);
    CHECK_LOCATION(e, file, 2, "nu");
    CHECK_WHAT(e, "missing ';'");
    CHECK_WHAT(e, "rho0");
    CHECK_WHAT(e, "line 3");
    const std::string header =
        "--> sphSuite FATAL ERROR in file \"" + file + "\", line 2, key 'nu':";
    BOOST_TEST(std::string(e.what()).rfind(header, 0) == 0, e.what());

    e = parseError("sub\n{\n    a 1\n}\n");  // '}' right after a value
    CHECK_LOCATION(e, "case/system/dict", 3, "a");
    CHECK_WHAT(e, "missing ';'");

    e = parseError("v (1 2)\nw 3;\n");
    CHECK_LOCATION(e, "case/system/dict", 1, "v");
    CHECK_WHAT(e, "missing ';'");

    // OpenFOAM's sized lists span lines without being a missing ';'.
    const Dictionary d = Dictionary::fromString("v 3\n(\n1\n2\n3\n)\n;\n", "sized");
    BOOST_TEST(d.get<std::vector<double>>("v") == std::vector<double>({1, 2, 3}));
}

BOOST_AUTO_TEST_CASE(unbalancedBracesAndParentheses)
{
    FatalError e = parseError("a 1;\ngeometry\n{\n    width 1;\n\n");
    CHECK_LOCATION(e, "case/system/dict", 3, "geometry");
    CHECK_WHAT(e, "'{' opened at line 3 is never closed");

    e = parseError("a { b { c 1; }\n}\n}\nd 2;\n");
    BOOST_TEST(e.line() == 3);
    CHECK_WHAT(e, "unexpected '}'");

    e = parseError("a 1;\npoints ((0 0) (1 1);\n");
    CHECK_LOCATION(e, "case/system/dict", 2, "points");
    CHECK_WHAT(e, "'(' opened at line 2 is never closed");

    e = parseError("a 1;\n\nv (1 2));\n");
    CHECK_LOCATION(e, "case/system/dict", 3, "v");
    CHECK_WHAT(e, "unexpected ')'");

    e = parseError("v (1\n 2]\n;");
    BOOST_TEST(e.line() == 2);
    CHECK_WHAT(e, "closed by ']'");

    e = parseError("a 1;\n) b 2;\n");
    BOOST_TEST(e.line() == 2);
    CHECK_WHAT(e, "unexpected ')'");

    e = parseError("v (1 2 {a 1;});\n");
    CHECK_WHAT(e, "unexpected '{' inside a list");

    e = parseError("x (1\n2\n");  // '(' still open at the end of the file
    CHECK_LOCATION(e, "case/system/dict", 1, "x");
    CHECK_WHAT(e, "unexpected end of file");
}

BOOST_AUTO_TEST_CASE(unterminatedCommentAndString)
{
    FatalError e = parseError("a 1;\nb 2; /* starts here\n c 3;\n");
    CHECK_LOCATION(e, "case/system/dict", 2, "");
    CHECK_WHAT(e, "unterminated comment");
    CHECK_WHAT(e, "line 2");

    e = parseError("a 1;\ntitle \"no end;\nb \"x\";\n");  // not closed by the next line's '"'
    CHECK_LOCATION(e, "case/system/dict", 2, "title");
    CHECK_WHAT(e, "unterminated string");

    e = parseError("title \"at eof");
    CHECK_WHAT(e, "unterminated string");
}

BOOST_AUTO_TEST_CASE(truncatedFile)
{
    FatalError e = parseError("nu 1e-6;\nrho0 10");
    CHECK_LOCATION(e, "case/system/dict", 2, "rho0");
    CHECK_WHAT(e, "unexpected end of file");
    CHECK_WHAT(e, "'rho0'");
    CHECK_WHAT(e, "line 2");

    e = parseError("nu 1e-6;\nsub { a 1; b");
    CHECK_LOCATION(e, "case/system/dict", 2, "b");
    CHECK_WHAT(e, "unexpected end of file");
}

BOOST_AUTO_TEST_CASE(unknownMacro)
{
    FatalError e = parseError("a 1;\n\nb ( $a $foo );\n");
    CHECK_LOCATION(e, "case/system/dict", 3, "b");
    CHECK_WHAT(e, "$foo");
    CHECK_WHAT(e, "unknown macro");

    // Self-reference: not yet defined when it is read, so an error and no recursion.
    e = parseError("a $a;\n");
    CHECK_LOCATION(e, "case/system/dict", 1, "a");
    CHECK_WHAT(e, "$a");

    // A macro is not visible from a sibling dictionary.
    e = parseError("s1 { x 1; }\ns2 { y $x; }\n");
    CHECK_WHAT(e, "unknown macro '$x'");

    e = parseError("val 1;\ns { $val; }\n");
    CHECK_WHAT(e, "must name a sub-dictionary");
    e = parseError("d { x 1; }\nv (1 $d);\n");
    CHECK_WHAT(e, "must be the whole value");
}

BOOST_AUTO_TEST_CASE(missingRequiredKey)
{
    const Dictionary d = Dictionary::fromString("widht 1;\nheight 2;\ngeometry\n{\n  Nx 3;\n}\n",
                                                "case/system/blockDict");
    FatalError e = fatalFrom([&] { d.get<double>("width"); });
    CHECK_LOCATION(e, "case/system/blockDict", 0, "width");
    CHECK_WHAT(e, "missing required keyword 'width'");
    CHECK_WHAT(e, "top-level");
    CHECK_WHAT(e, "did you mean 'widht'?");

    e = fatalFrom([&] { d.get<double>("depth"); });
    BOOST_TEST(!contains(e.what(), "did you mean"), e.what());

    const Dictionary& g = d.subDict("geometry");
    e = fatalFrom([&] { g.get<int>("nx"); });  // case-insensitive suggestion
    CHECK_LOCATION(e, "case/system/blockDict", 3, "nx");
    CHECK_WHAT(e, "dictionary 'geometry'");
    CHECK_WHAT(e, "did you mean 'Nx'?");

    e = fatalFrom([&] { d.tokens("nothing"); });
    CHECK_WHAT(e, "missing required keyword 'nothing'");
}

BOOST_AUTO_TEST_CASE(wrongTypes)
{
    const std::string text = "a 1e-6x;\n"
                             "b abc;\n"
                             "c 1.2.3;\n"
                             "d 2.5;\n"
                             "e maybe;\n"
                             "f (1 2);\n"
                             "g (1 2 3);\n"
                             "h ((0 0) (1 1 1));\n"
                             "i 1 2;\n"
                             "j \"1.5\";\n"
                             "k 1e999;\n"
                             "l 3000000000;\n"
                             "m (1 (2 3));\n"
                             "n 4(1 2 3);\n"
                             "o inf;\n"
                             "p nan;\n"
                             "q 0x10;\n"
                             "r ;\n"
                             "s { x 1; }\n"
                             "t (0 0) (1 1);\n";
    const Dictionary d = Dictionary::fromString(text, "types");
    const auto check = [&](const std::function<void()>& f, const std::string& key, int line,
                           const std::vector<std::string>& parts) {
        const FatalError e = fatalFrom(f);
        CHECK_LOCATION(e, "types", line, key);
        for (const std::string& p : parts) CHECK_WHAT(e, p);
    };
    check([&] { d.get<double>("a"); }, "a", 1, {"expected a number", "'1e-6x'"});
    check([&] { d.get<double>("b"); }, "b", 2, {"expected a number", "'abc'"});
    check([&] { d.get<double>("c"); }, "c", 3, {"'1.2.3'"});
    check([&] { d.get<int>("d"); }, "d", 4, {"expected an integer", "'2.5'"});
    check([&] { d.get<long>("d"); }, "d", 4, {"expected an integer"});
    check([&] { d.get<bool>("e"); }, "e", 5, {"expected a switch", "'maybe'"});
    check([&] { d.get<double>("f"); }, "f", 6, {"expected a number", "found a list '(1 2)'"});
    check([&] { d.get<std::string>("f"); }, "f", 6, {"found a list"});
    check([&] { d.get<sph::Vec<2>>("g"); }, "g", 7,
          {"expected a vector of 2 components", "found 3"});
    check([&] { d.get<sph::Vec<3>>("f"); }, "f", 6,
          {"expected a vector of 3 components", "found 2"});
    check([&] { d.get<std::vector<sph::Vec<2>>>("h"); }, "h", 8,
          {"expected a vector of 2 components", "found 3", "element 2"});
    check([&] { d.get<std::vector<sph::Vec<2>>>("f"); }, "f", 6,
          {"expected a list of 2-vectors"});
    check([&] { d.get<double>("i"); }, "i", 9, {"several tokens", "'1 2'"});
    check([&] { d.get<double>("j"); }, "j", 10, {"expected a number", "\"1.5\""});
    check([&] { d.get<double>("k"); }, "k", 11, {"out of the range"});
    check([&] { d.get<int>("l"); }, "l", 12, {"out of the range of int"});
    BOOST_TEST(d.get<long>("l") == 3000000000L);
    check([&] { d.get<std::vector<double>>("m"); }, "m", 13, {"found a list '(2 3)'"});
    check([&] { d.get<std::vector<double>>("n"); }, "n", 14, {"list size 4", "3 elements"});
    check([&] { d.get<double>("o"); }, "o", 15, {"'inf'"});
    check([&] { d.get<double>("p"); }, "p", 16, {"'nan'"});
    check([&] { d.get<double>("q"); }, "q", 17, {"'0x10'"});
    check([&] { d.get<double>("r"); }, "r", 18, {"empty value"});
    check([&] { d.get<double>("s"); }, "s", 19, {"found a sub-dictionary"});
    check([&] { d.get<std::vector<double>>("b"); }, "b", 2, {"expected a list of numbers"});
    check([&] { d.get<sph::Vec<2>>("t"); }, "t", 20, {"more after the list"});
    check([&] { d.get<std::vector<std::string>>("m"); }, "m", 13, {"found a list '(2 3)'"});
    // Present but ill-typed is an error even with a default.
    check([&] { d.getOrDefault<double>("b", 1.0); }, "b", 2, {"'abc'"});
}

BOOST_AUTO_TEST_CASE(rangeChecks)
{
    const Dictionary d = Dictionary::fromString("zero 0;\nneg -1.5;\nalpha 1.5;\n", "ranges");
    FatalError e = fatalFrom([&] { d.getPositive("zero"); });
    CHECK_LOCATION(e, "ranges", 1, "zero");
    CHECK_WHAT(e, "must be positive (> 0), found 0");
    e = fatalFrom([&] { d.getNonNegative("neg"); });
    CHECK_LOCATION(e, "ranges", 2, "neg");
    CHECK_WHAT(e, "must be non-negative (>= 0), found -1.5");
    BOOST_TEST(d.getNonNegative("zero") == 0.0);
    e = fatalFrom([&] { d.getInRange("alpha", 0.0, 1.0); });
    CHECK_LOCATION(e, "ranges", 3, "alpha");
    CHECK_WHAT(e, "[0, 1]");
    CHECK_WHAT(e, "found 1.5");
    e = fatalFrom([&] { d.getInRange("neg", -1.0, 1.0); });
    CHECK_WHAT(e, "below the lower bound");
    BOOST_TEST(d.getInRange("alpha", 1.5, 1.5) == 1.5);  // bounds are inclusive
    e = fatalFrom([&] { d.getPositive("missing"); });
    CHECK_WHAT(e, "missing required keyword 'missing'");
}

BOOST_AUTO_TEST_CASE(invalidWord)
{
    const Dictionary d = Dictionary::fromString("a 1;\n\nkernel wendlan;\n", "kernels");
    const FatalError e =
        fatalFrom([&] { d.getWord("kernel", {"wendland", "cubic", "quintic"}); });
    CHECK_LOCATION(e, "kernels", 3, "kernel");
    CHECK_WHAT(e, "Unknown kernel 'wendlan'. Valid: (wendland cubic quintic)");
    CHECK_WHAT(e, "did you mean 'wendland'?");
}

BOOST_AUTO_TEST_CASE(allowKeysRejectsUnknown)
{
    const Dictionary d = Dictionary::fromString("width 1;\n\nwidht 2;\nsub { a 1; }\n",
                                                "case/system/geometry");
    d.allowKeys({"width", "widht", "sub"});
    const FatalError e = fatalFrom([&] { d.allowKeys({"width", "height", "sub"}); });
    CHECK_LOCATION(e, "case/system/geometry", 3, "widht");
    CHECK_WHAT(e, "unknown keyword 'widht'");
    CHECK_WHAT(e, "did you mean 'width'?");
    CHECK_WHAT(e, "Valid: (width height sub)");
    const FatalError s = fatalFrom([&] { d.subDict("sub").allowKeys({"b"}); });
    CHECK_LOCATION(s, "case/system/geometry", 4, "a");
    CHECK_WHAT(s, "dictionary 'sub'");
}

BOOST_AUTO_TEST_CASE(subDictErrors)
{
    const Dictionary d = Dictionary::fromString("value 1;\ngeometry { a 1; }\n", "dicts");
    FatalError e = fatalFrom([&] { d.subDict("value"); });
    CHECK_LOCATION(e, "dicts", 1, "value");
    CHECK_WHAT(e, "is a value entry, expected a sub-dictionary");
    e = fatalFrom([&] { d.subDict("geometri"); });
    CHECK_LOCATION(e, "dicts", 0, "geometri");
    CHECK_WHAT(e, "missing required sub-dictionary 'geometri'");
    CHECK_WHAT(e, "did you mean 'geometry'?");
    e = fatalFrom([&] { d.tokens("geometry"); });
    CHECK_WHAT(e, "found a sub-dictionary");
    e = parseError("FoamFile 1;\n");
    CHECK_WHAT(e, "FoamFile");
}

BOOST_AUTO_TEST_CASE(fatalAtKey)
{
    const Dictionary d = Dictionary::fromString("width 1;\nsub\n{\n    dx 2;\n}\n", "case/dict");
    FatalError e = fatalFrom([&] { d.fatal("width", "dx is larger than width"); });
    CHECK_LOCATION(e, "case/dict", 1, "width");
    BOOST_TEST(e.reason() == "dx is larger than width");
    const Dictionary& sub = d.subDict("sub");
    e = fatalFrom([&] { sub.fatal("dx", "too big"); });
    CHECK_LOCATION(e, "case/dict", 4, "dx");
    e = fatalFrom([&] { sub.fatal("absent", "needed"); });
    CHECK_LOCATION(e, "case/dict", 2, "absent");
    BOOST_TEST(std::string(e.what())
               == "--> sphSuite FATAL ERROR in file \"case/dict\", line 2, key 'absent':\n"
                  "    needed");
}

BOOST_AUTO_TEST_CASE(binaryInput)
{
    FatalError e = parseError(std::string("a 1;\nb \0\0\x01 2;\n", 14));
    CHECK_LOCATION(e, "case/system/dict", 2, "b");
    CHECK_WHAT(e, "invalid byte 0x00");
    e = parseError(std::string("\x7f" "ELF\x02\x01\x01", 7));
    CHECK_WHAT(e, "binary");
    e = parseError("a \xc3\xa9t\xc3\xa9;\n");  // non-ASCII outside a string
    CHECK_WHAT(e, "non-ASCII");
    // ... but fine inside strings and comments.
    const Dictionary d = Dictionary::fromString("// \xc3\xa9\nname \"\xc3\xa9t\xc3\xa9\";\n", "u");
    BOOST_TEST(d.get<std::string>("name") == "\xc3\xa9t\xc3\xa9");
}

BOOST_AUTO_TEST_CASE(boundedRecursion)
{
    // 100000 nested sub-dictionaries or lists: an error, not a stack overflow.
    std::string braces;
    for (int i = 0; i < 100000; ++i) braces += "a { ";
    FatalError e = parseError(braces);
    CHECK_WHAT(e, "nested more than");
    e = parseError("v " + std::string(100000, '(') + std::string(100000, ')') + ";");
    CHECK_WHAT(e, "nested more than");

    // Each 'a { b $a; }' copies a one level deeper: bounded too.
    std::string growing = "a { x 1; }\n";
    for (int i = 0; i < 200; ++i) growing += "a { b $a; }\n";
    e = parseError(growing);
    CHECK_WHAT(e, "levels deep");

    // Lists pasted into lists grow only to a bounded depth.
    std::string deepList = "l0 (1);\n";
    for (int i = 1; i < 200; ++i)
        deepList += "l" + std::to_string(i) + " ($l" + std::to_string(i - 1) + ");\n";
    e = parseError(deepList);
    CHECK_WHAT(e, "levels deep");

    // Doubling macros would need 2^40 tokens: refused by the size bound.
    std::string doubling = "a0 (1 1);\n";
    for (int i = 1; i < 40; ++i)
    {
        const std::string prev = "$a" + std::to_string(i - 1);
        doubling += "a" + std::to_string(i) + " (" + prev + " " + prev + ");\n";
    }
    e = parseError(doubling);
    CHECK_WHAT(e, "grows beyond");
}

namespace
{

// Parse 'text' and run every typed look-up on what was parsed; anything but FatalError fails.
// Returns whether the text parsed.
bool parseAndLookUp(const std::string& text, const std::string& file, int n)
{
    try
    {
        const Dictionary d = Dictionary::fromString(text, file);
        for (const std::string& k : d.keys())
        {
            const std::vector<std::function<void()>> lookups = {
                [&] { d.get<double>(k); },
                [&] { d.get<int>(k); },
                [&] { d.get<long>(k); },
                [&] { d.get<bool>(k); },
                [&] { d.get<std::string>(k); },
                [&] { d.get<sph::Vec<2>>(k); },
                [&] { d.get<sph::Vec<3>>(k); },
                [&] { d.get<std::vector<double>>(k); },
                [&] { d.get<std::vector<std::string>>(k); },
                [&] { d.get<std::vector<sph::Vec<2>>>(k); },
                [&] { d.get<std::vector<sph::Vec<3>>>(k); },
                [&] { d.getInRange(k, 0.0, 1.0); },
                [&] { d.subDict(k).keys(); },
                [&] { d.tokens(k); },
                [&] { d.allowKeys({"a"}); }};
            for (const auto& f : lookups)
            {
                try
                {
                    f();
                }
                catch (const FatalError& e)
                {
                    BOOST_CHECK(!e.reason().empty());
                }
            }
        }
        return true;
    }
    catch (const FatalError& e)
    {
        BOOST_CHECK(!e.reason().empty());
    }
    catch (const std::exception& e)
    {
        BOOST_ERROR("input " << n << " threw a non-FatalError: " << e.what());
    }
    return false;
}

} // namespace

BOOST_AUTO_TEST_CASE(randomInputOnlyThrowsFatalError)
{
    // An empty folder as the include base, so random #include names find nothing real.
    TempDir tmp;
    const std::string file = (tmp.path / "x/y/z/fuzz").string();
    fs::create_directories(tmp.path / "x/y/z");
    std::mt19937 rng(20240601u);
    std::uniform_int_distribution<int> length(0, 200);

    // Bytes from an alphabet rich in syntax characters, with some snippets and binary bytes.
    const std::string alphabet = "{}();$#/*\"\n \t{}();$#/*\"abcxyz019.-eE_[]:\\";
    const std::vector<std::string> snippets = {
        "#include ", "#remove ", "#inputMode ", "$a", "${a}", "$:a", "$..a", "a 1;", "b {",
        "}", "(", ")", "/*", "*/", "//", "\"s\"", "FoamFile", "(1 2)", "1e-6", "2(1 2)",
        "[0 1]", std::string(1, '\0'), "\x01", "\xff", "\n"};
    std::uniform_int_distribution<std::size_t> pickChar(0, alphabet.size() - 1);
    std::uniform_int_distribution<std::size_t> pickSnippet(0, snippets.size() - 1);
    std::uniform_int_distribution<int> coin(0, 3);
    int parsed = 0;
    for (int n = 0; n < 2000; ++n)
    {
        std::string text;
        const int len = length(rng);
        while (static_cast<int>(text.size()) < len)
        {
            text += coin(rng) == 0 ? snippets[pickSnippet(rng)]
                                   : std::string(1, alphabet[pickChar(rng)]);
        }
        parsed += parseAndLookUp(text, file, n);
    }
    BOOST_TEST_MESSAGE(parsed << " of 2000 random byte strings parsed without error");

    // Random but mostly well-formed entries (some damaged): many parse, so the typed look-ups
    // run on all kinds of values.
    const std::vector<std::string> keys = {"a", "b", "c", "a", "FoamFile"};
    const std::vector<std::string> values = {
        "1", "-2.5", "1e-6", "yes", "(1 2)", "(1 2 3)", "((0 0) (1 1))", "((0 0 1))", "$a",
        "($a 1)", "\"s\"", "[0 1 0] 2", "3(1 2 3)", "word", "(a \"b\")", "", "$b", "$:a",
        "()", "(1 (2))", "2.5.1"};
    const std::string damage = "{}();$\"";
    std::uniform_int_distribution<std::size_t> pickKey(0, keys.size() - 1);
    std::uniform_int_distribution<std::size_t> pickValue(0, values.size() - 1);
    std::uniform_int_distribution<std::size_t> pickDamage(0, damage.size() - 1);
    std::uniform_int_distribution<int> entries(0, 8);
    std::uniform_int_distribution<int> percent(0, 99);
    parsed = 0;
    for (int n = 0; n < 2000; ++n)
    {
        std::string text;
        int open = 0;
        for (int k = entries(rng); k > 0; --k)
        {
            const int roll = percent(rng);
            if (roll < 15)
            {
                text += keys[pickKey(rng)] + " {\n";
                ++open;
            }
            else if (roll < 25 && open > 0)
            {
                text += "}\n";
                --open;
            }
            else if (roll < 30)
            {
                text += "$a;\n";
            }
            else
            {
                text += keys[pickKey(rng)] + " " + values[pickValue(rng)] + ";\n";
            }
        }
        text += std::string(static_cast<std::size_t>(open), '}');
        if (percent(rng) < 10 && !text.empty())
        {
            std::uniform_int_distribution<std::size_t> where(0, text.size() - 1);
            text.insert(where(rng), 1, damage[pickDamage(rng)]);
        }
        parsed += parseAndLookUp(text, file, n);
    }
    BOOST_TEST_MESSAGE(parsed << " of 2000 random token strings parsed without error");
}
