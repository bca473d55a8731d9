#include "abinitio/ShaderES.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <map>
#include <regex>
#include <set>

namespace abinitio {

namespace {

// The lines that follow "#version 300 es": a precision for every type ES leaves without a default.
const char *esHeader =
    "#version 300 es\n"
    "precision highp float; precision highp int; precision highp sampler2D; precision highp samplerCube;\n"
    "precision highp sampler3D; precision highp sampler2DShadow; precision highp samplerCubeShadow;\n"
    "precision highp sampler2DArray; precision highp sampler2DArrayShadow; precision highp isampler2D;\n"
    "precision highp usampler2D;\n";

// code with its comments blanked out (newlines kept), so that searches skip them at the same offsets.
std::string WithoutComments(const std::string &code) {
    std::string out = code;
    for (size_t i = 0; i < out.size(); i++) {
        if (out.compare(i, 2, "//") == 0) {
            for (; i < out.size() && out[i] != '\n'; i++) out[i] = ' ';
        } else if (out.compare(i, 2, "/*") == 0) {
            size_t end = out.find("*/", i + 2);
            end = end == std::string::npos ? out.size() : end + 2;
            for (; i < end; i++)
                if (out[i] != '\n') out[i] = ' ';
            i--;
        }
    }
    return out;
}

std::string Trim(const std::string &s) {
    size_t a = s.find_first_not_of(" \t\r\n"), b = s.find_last_not_of(" \t\r\n");
    return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

// s split at its commas outside parentheses and brackets.
std::vector<std::string> SplitTopLevel(const std::string &s) {
    std::vector<std::string> parts(1);
    int depth = 0;
    for (char c : s) {
        if (c == '(' || c == '[') depth++;
        if (c == ')' || c == ']') depth--;
        if (c == ',' && depth == 0)
            parts.emplace_back();
        else
            parts.back() += c;
    }
    return parts;
}

// A GLSL numeric literal (1, .5, -2e3, 4u, 1.0f) or true / false, into *value.
bool ParseScalar(const std::string &text, float *value) {
    std::string t = Trim(text);
    if (t == "true" || t == "false") {
        *value = t == "true" ? 1.f : 0.f;
        return true;
    }
    if (!t.empty() && (t.back() == 'f' || t.back() == 'F' || t.back() == 'u' || t.back() == 'U'))
        t.pop_back();
    if (t.empty()) return false;
    char *end = nullptr;
    *value = std::strtof(t.c_str(), &end);
    return end == t.c_str() + t.size();
}

// The values of an initializer of the given type: a literal, or the type's constructor of literals
// (one splats a vector and fills a matrix's diagonal). False if it is anything else.
bool ParseInitializer(const std::string &type, const std::string &init, std::vector<float> *values) {
    int n = ComponentCount(type);
    if (n == 0) return false;
    std::string t = Trim(init);
    float v;
    if (ParseScalar(t, &v)) {
        if (n != 1) return false;
        *values = {v};
        return true;
    }
    if (t.compare(0, type.size(), type) != 0) return false;
    std::string rest = Trim(t.substr(type.size()));
    if (rest.size() < 2 || rest.front() != '(' || rest.back() != ')') return false;
    std::vector<float> args;
    for (const std::string &a : SplitTopLevel(rest.substr(1, rest.size() - 2))) {
        if (!ParseScalar(a, &v)) return false;
        args.push_back(v);
    }
    bool matrix = type.compare(0, 3, "mat") == 0;
    if (args.size() == 1 && matrix) {
        int side = type[3] - '0';
        values->assign(size_t(n), 0.f);
        for (int i = 0; i < side; i++) (*values)[size_t(i * side + i)] = args[0];
    } else if (args.size() == 1) {
        values->assign(size_t(n), args[0]);
    } else if (int(args.size()) == n) {
        *values = args;
    } else {
        return false;
    }
    return true;
}

struct Edit {
    size_t from, to;
    std::string text;
};

// The uniform declarations with initializers, as edits that drop the initializers (keeping the
// line count), and their values into shader->defaults.
void MoveUniformInitializers(const std::string &code, const std::string &mask, ESShader *shader,
                             std::vector<Edit> *edits) {
    static const std::regex uniformWord(R"(\buniform\s)");
    for (auto it = std::sregex_iterator(mask.begin(), mask.end(), uniformWord); it != std::sregex_iterator();
         ++it) {
        size_t start = size_t(it->position()), semi = mask.find(';', start);
        if (semi == std::string::npos) break;
        size_t brace = mask.find('{', start);
        if (brace < semi) continue;  // a uniform block
        std::string statement = mask.substr(start + 7, semi - start - 7);
        if (statement.find('=') == std::string::npos) continue;
        std::smatch m;
        static const std::regex head(R"(^\s*((?:lowp|mediump|highp)\s+)?(\w+)\s+)");
        if (!std::regex_search(statement, m, head)) continue;
        std::string precision = m[1].str(), type = m[2].str();
        std::string declared;
        bool ok = true;
        for (const std::string &part : SplitTopLevel(statement.substr(size_t(m.length(0))))) {
            size_t eq = part.find('=');
            std::string name = Trim(part.substr(0, eq));
            if (eq != std::string::npos) {
                UniformDefault d{type, name, {}};
                if (name.find('[') != std::string::npos ||
                    !ParseInitializer(type, part.substr(eq + 1), &d.values)) {
                    ok = false;
                    shader->error = "cannot move the initializer of uniform " + type + " " + name +
                                    " (ES has none): only literals and constructors of literals";
                    break;
                }
                shader->defaults.push_back(d);
            }
            declared += (declared.empty() ? "" : ", ") + name;
        }
        if (!ok) continue;
        std::string text = "uniform " + precision + type + " " + declared;
        text += std::string(size_t(std::count(code.begin() + long(start), code.begin() + long(semi), '\n')),
                            '\n');
        edits->push_back({start, semi, text});
    }
}

struct Token {
    size_t at, length;
    std::string text;
    bool number, word;
};

// The tokens of code (comments already blanked): words, numbers, and operators of one or two characters.
std::vector<Token> Tokens(const std::string &code) {
    std::vector<Token> tokens;
    static const char *pairs[] = {"==", "!=", "<=", ">=", "&&", "||", "++", "--",
                                  "+=", "-=", "*=", "/=", "%=", "<<", ">>"};
    for (size_t i = 0; i < code.size();) {
        unsigned char c = (unsigned char)code[i];
        if (std::isspace(c)) {
            i++;
        } else if (std::isalpha(c) || c == '_') {
            size_t j = i;
            while (j < code.size() && (std::isalnum((unsigned char)code[j]) || code[j] == '_')) j++;
            tokens.push_back({i, j - i, code.substr(i, j - i), false, true});
            i = j;
        } else if (std::isdigit(c) ||
                   (c == '.' && i + 1 < code.size() && std::isdigit((unsigned char)code[i + 1]))) {
            size_t j = i;
            while (j < code.size() &&
                   (std::isalnum((unsigned char)code[j]) || code[j] == '.' ||
                    ((code[j] == '+' || code[j] == '-') && (code[j - 1] == 'e' || code[j - 1] == 'E'))))
                j++;
            tokens.push_back({i, j - i, code.substr(i, j - i), true, false});
            i = j;
        } else {
            size_t n = 1;
            for (const char *p : pairs)
                if (code.compare(i, 2, p) == 0) n = 2;
            tokens.push_back({i, n, code.substr(i, n), false, false});
            i += n;
        }
    }
    return tokens;
}

bool IsIntType(const std::string &w) {
    return w == "int" || w == "uint" || w == "ivec2" || w == "ivec3" || w == "ivec4" || w == "uvec2" ||
           w == "uvec3" || w == "uvec4";
}

bool IsOperator(const std::string &t) {
    static const char *ops[] = {"=", "==", "!=", "<",  ">",  "<=", ">=", "+", "-",  "*", "/",
                                "%", "+=", "-=", "*=", "/=", "%=", "?",  ":", "&&", "||"};
    for (const char *o : ops)
        if (t == o) return true;
    return false;
}

// Integer literals in float context written as floats (ES has no implicit int-to-float conversion:
// "2 * p / viewport - 1" must be "2.0 * p / viewport - 1.0"). A literal stays an integer where the
// context is an integer one: an array index or size, a layout qualifier, a preprocessor line, an
// integer constructor or texelFetch / textureSize, a case label, next to %, <<, >>, &, |, ^, or one
// operator away from a name declared with an integer type (gl_VertexID and gl_InstanceID too).
std::string FloatLiterals(const std::string &code) {
    std::string mask = WithoutComments(code);
    std::vector<Token> t = Tokens(mask);
    std::set<std::string> ints = {"gl_VertexID", "gl_InstanceID"};
    for (size_t i = 0; i + 1 < t.size(); i++) {
        if (!IsIntType(t[i].text) || !t[i + 1].word) continue;
        // the declared names: after the type, and after each comma at this level until ; or )
        int depth = 0;
        for (size_t j = i + 1; j < t.size(); j++) {
            const std::string &x = t[j].text;
            if (x == "(" || x == "[") depth++;
            if (x == ")" || x == "]") {
                if (depth == 0) break;
                depth--;
            }
            if (x == ";" || x == "{") break;
            if (depth == 0 && t[j].word && (j == i + 1 || t[j - 1].text == ",")) ints.insert(x);
        }
    }
    // which arguments are integers, by callee: a struct's constructor (its fields) and the
    // shader's own functions (their parameters), e.g. Hit(1e30, p, n, -1, -1)
    std::map<std::string, std::vector<bool>> integerArguments;
    for (size_t i = 0; i + 2 < t.size(); i++) {
        if (t[i].text == "struct" && t[i + 1].word && t[i + 2].text == "{") {
            std::vector<bool> fields;
            std::string type;
            for (size_t j = i + 3; j < t.size() && t[j].text != "}"; j++) {
                if (type.empty() && t[j].word) {
                    type = t[j].text;
                } else if (t[j].word && (t[j - 1].text == "," || t[j - 1].text == type)) {
                    fields.push_back(IsIntType(type));
                } else if (t[j].text == ";") {
                    type.clear();
                }
            }
            integerArguments[t[i + 1].text] = fields;
        } else if (t[i].word && t[i + 1].word && t[i + 2].text == "(") {  // type name(type a, type b) {
            std::vector<bool> parameters;
            size_t j = i + 3;
            for (; j + 1 < t.size() && t[j].text != ")"; j++)
                if (t[j].word && t[j + 1].word) parameters.push_back(IsIntType(t[j].text));
            if (j + 1 < t.size() && t[j + 1].text == "{") integerArguments[t[i + 1].text] = parameters;
        }
    }
    // the name of the integer operand ending at token k (a.b.c: c a struct's int member, or a an
    // integer vector whose components these are), or "" if it is not one
    auto operandEndingAt = [&](long k) -> std::string {
        if (k < 0 || !t[size_t(k)].word) return "";
        if (ints.count(t[size_t(k)].text)) return t[size_t(k)].text;
        while (k >= 2 && t[size_t(k)].word && t[size_t(k - 1)].text == ".") k -= 2;
        return k >= 0 && t[size_t(k)].word ? t[size_t(k)].text : "";
    };
    auto operandStartingAt = [&](size_t k) -> std::string {
        return k < t.size() && t[k].word ? t[k].text : "";
    };
    auto integerOperator = [](const std::string &o) {
        return o == "%" || o == "<<" || o == ">>" || o == "&" || o == "|" || o == "^" || o == "%=";
    };
    std::vector<std::string> calls;  // the enclosing parentheses' callee (or "" / "[" / "layout")
    std::vector<size_t> arguments;   // and which of its arguments this is
    std::vector<size_t> converted;
    std::vector<bool> keptInt(t.size(), false);  // literals left integers (so "k % 2 == 0" stays int)
    bool preprocessor = false;
    size_t lineStart = 0;
    for (size_t i = 0; i < t.size(); i++) {
        size_t line = mask.rfind('\n', t[i].at);
        line = line == std::string::npos ? 0 : line + 1;
        if (line != lineStart || i == 0) lineStart = line, preprocessor = t[i].text == "#";
        const std::string &x = t[i].text;
        if (x == "(" || x == "[") {
            calls.push_back(x == "[" ? "[" : i > 0 && t[i - 1].word ? t[i - 1].text : "");
            arguments.push_back(0);
            continue;
        }
        if ((x == ")" || x == "]") && !calls.empty()) {
            calls.pop_back();
            arguments.pop_back();
            continue;
        }
        if (x == "," && !arguments.empty()) arguments.back()++;
        if (!t[i].number || preprocessor) continue;
        if (x.find_first_not_of("0123456789") != std::string::npos) continue;  // 1.0, 1e3, 4u, 0x10
        std::string call = calls.empty() ? "" : calls.back();
        if (call == "[" || call == "layout" || IsIntType(call) || call == "texelFetch" ||
            call == "textureSize" || call == "bitfieldExtract" || (i > 0 && t[i - 1].text == "case") ||
            (integerArguments.count(call) && arguments.back() < integerArguments[call].size() &&
             integerArguments[call][arguments.back()])) {
            keptInt[i] = true;
            continue;
        }
        bool intContext = false;
        if (i >= 1 && IsOperator(t[i - 1].text)) {
            if (integerOperator(t[i - 1].text)) intContext = true;
            if (i >= 2 && ints.count(operandEndingAt(long(i) - 2))) intContext = true;
            if (i >= 2 && t[i - 2].number && keptInt[i - 2]) intContext = true;
            if (i >= 2 && t[i - 2].text == ")") {
                // int(x) * 2, (gl_VertexID & 1) * 4: an integer call or group before the operator (a
                // group with an integer name or operator in it, and no float literal)
                int depth = 0;
                for (long k = long(i) - 2; k >= 0; k--) {
                    if (t[size_t(k)].text == ")") depth++;
                    if (t[size_t(k)].text == "(" && --depth == 0) {
                        bool call = k >= 1 && t[size_t(k - 1)].word;
                        if (call && IsIntType(t[size_t(k - 1)].text)) intContext = true;
                        if (!call) {
                            bool integer = false, real = false;
                            for (size_t j = size_t(k) + 1; j + 2 < i; j++) {
                                const Token &g = t[j];
                                if (ints.count(g.text) || integerOperator(g.text) || (g.number && keptInt[j]))
                                    integer = true;
                                if (g.number && g.text.find_first_of(".eE") != std::string::npos) real = true;
                            }
                            if (integer && !real) intContext = true;
                        }
                        break;
                    }
                }
            }
            if (t[i - 1].text == "-" && i >= 2 && IsOperator(t[i - 2].text) && i >= 3 &&
                ints.count(operandEndingAt(long(i) - 3)))
                intContext = true;  // i == -1
        }
        if (i >= 1 && integerOperator(t[i - 1].text)) intContext = true;
        if (i + 1 < t.size() && IsOperator(t[i + 1].text)) {
            if (integerOperator(t[i + 1].text)) intContext = true;
            if (ints.count(operandStartingAt(i + 2))) intContext = true;
        }
        if (i + 1 < t.size() && integerOperator(t[i + 1].text)) intContext = true;
        if (intContext)
            keptInt[i] = true;
        else
            converted.push_back(i);
    }
    std::string out = code;
    for (auto it = converted.rbegin(); it != converted.rend(); ++it)
        out.insert(t[*it].at + t[*it].length, ".0");
    return out;
}

}  // namespace

int ComponentCount(const std::string &type) {
    if (type == "float" || type == "int" || type == "uint" || type == "bool") return 1;
    static const std::regex vector(R"(^[biu]?vec([234])$)"), matrix(R"(^mat([234])$)");
    std::smatch m;
    if (std::regex_match(type, m, vector)) return std::stoi(m[1].str());
    if (std::regex_match(type, m, matrix)) return std::stoi(m[1].str()) * std::stoi(m[1].str());
    return 0;
}

UniformKind UniformKindOf(const std::string &type) {
    if (ComponentCount(type) == 0) return UniformKind::None;
    if (type.compare(0, 3, "mat") == 0) return UniformKind::Matrix;
    if (type == "float" || type[0] == 'v') return UniformKind::Float;
    if (type == "uint" || type[0] == 'u') return UniformKind::Uint;
    return UniformKind::Int;
}

ESShader ShaderToES(const std::string &code, ShaderStage stage) {
    ESShader out;
    std::string mask = WithoutComments(code);
    std::vector<Edit> edits;
    // The #version line goes (with whatever blank text is before it: ES wants it first).
    static const std::regex version(R"(^\s*#\s*version[^\n]*\n?)");
    std::smatch m;
    if (std::regex_search(mask, m, version)) edits.push_back({0, size_t(m.length(0)), ""});
    // No layout(location) on the outputs of a vertex shader or the inputs of a fragment shader.
    if (stage != ShaderStage::Other) {
        const std::regex varying(
            stage == ShaderStage::Vertex
                ? R"(layout\s*\(\s*location\s*=\s*\d+\s*\)(?=\s*(?:(?:flat|smooth|centroid)\s+)*out\b))"
                : R"(layout\s*\(\s*location\s*=\s*\d+\s*\)(?=\s*(?:(?:flat|smooth|centroid)\s+)*in\b))");
        for (auto it = std::sregex_iterator(mask.begin(), mask.end(), varying); it != std::sregex_iterator();
             ++it)
            edits.push_back({size_t(it->position()), size_t(it->position() + it->length()), ""});
    }
    static const std::regex noperspective(R"(\bnoperspective\b)");
    for (auto it = std::sregex_iterator(mask.begin(), mask.end(), noperspective);
         it != std::sregex_iterator(); ++it)
        edits.push_back({size_t(it->position()), size_t(it->position() + it->length()), ""});
    MoveUniformInitializers(code, mask, &out, &edits);
    std::sort(edits.begin(), edits.end(), [](const Edit &a, const Edit &b) { return a.from > b.from; });
    out.code = code;
    for (const Edit &e : edits) out.code.replace(e.from, e.to - e.from, e.text);
    out.code = esHeader + FloatLiterals(out.code);
    return out;
}

}  // namespace abinitio
