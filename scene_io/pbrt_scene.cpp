#include "scene_io/pbrt_scene.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>

#include "picture_io/image_file.h"
#include "scene_io/pbrt_named_spectra.h"
#include "scene_io/pbrt_parser.h"
#include "scene_io/pbrt_transform.h"
#include "spectral/error.h"
#include "spectral/named_spectra.h"
#include "spectral/photometry.h"
#include "spectral/rgb_to_spectrum.h"

namespace candela {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr double kPiValue = 3.14159265358979323846;

// A JSON number: an integer where the value is one (so 16 prints as 16, not 16.0).
json num(double v) {
    if (v == std::floor(v) && std::abs(v) < 9.0e15) return json(static_cast<int64_t>(v));
    return json(v);
}
json vec(const Vec3& v) { return json::array({num(v.x), num(v.y), num(v.z)}); }

std::string pointerSegment(const std::string& k) {
    std::string s;
    for (char c : k) s += c == '~' ? "~0" : (c == '/' ? "~1" : std::string(1, c));
    return s;
}

enum class SpectrumKind { Albedo, Unbounded, Illuminant };

struct GraphicsState {
    PbrtMatrix ctm;
    bool reverse_orientation = false;
    std::string material;  // JSON material name; "" = pbrt's default (diffuse 0.5)
    bool interface_material = false;
    std::optional<PbrtStatement> area_light;
    std::map<std::string, std::vector<PbrtParam>> attributes;  // Attribute "shape" ... defaults
};

struct ObjectDefinition {
    std::vector<std::pair<PbrtStatement, GraphicsState>> shapes;
};

class Converter;

// The parameters of one statement, with the Attribute defaults for its kind; every lookup marks
// the parameter used, and finish() reports those never looked up.
class Params {
  public:
    Params(Converter& c, const PbrtStatement& st, const std::vector<PbrtParam>* defaults,
           std::string what)
        : c_(c), st_(st), defaults_(defaults), what_(std::move(what)) {}

    const PbrtParam* find(const std::string& name) {
        used_.insert(name);
        for (const auto& p : st_.params)
            if (p.name == name) return &p;
        if (defaults_)
            for (const auto& p : *defaults_)
                if (p.name == name) return &p;
        return nullptr;
    }
    const PbrtParam* findTyped(const std::string& name, std::initializer_list<const char*> types) {
        const PbrtParam* p = find(name);
        if (!p) return nullptr;
        for (const char* t : types)
            if (p->type == t) return p;
        std::string list;
        for (const char* t : types) list += std::string(list.empty() ? "" : " or ") + t;
        throw InputError(p->loc.str() + ": " + what_ + ": parameter \"" + name + "\" must be " +
                         list + ", got " + p->type);
    }
    double getFloat(const std::string& name, double fallback) {
        const PbrtParam* p = findTyped(name, {"float"});
        return p ? one(*p).numbers[0] : fallback;
    }
    double getInt(const std::string& name, double fallback) {
        const PbrtParam* p = findTyped(name, {"integer"});
        return p ? one(*p).numbers[0] : fallback;
    }
    bool getBool(const std::string& name, bool fallback) {
        const PbrtParam* p = findTyped(name, {"bool"});
        return p ? one(*p).bools[0] : fallback;
    }
    std::string getString(const std::string& name, const std::string& fallback) {
        const PbrtParam* p = findTyped(name, {"string"});
        return p ? one(*p).strings[0] : fallback;
    }
    std::optional<Vec3> getPoint(const std::string& name) {
        const PbrtParam* p = findTyped(name, {"point"});
        if (!p) return std::nullopt;
        if (p->numbers.size() != 3)
            throw InputError(p->loc.str() + ": " + what_ + ": \"" + name + "\" takes one point3");
        return Vec3(p->numbers[0], p->numbers[1], p->numbers[2]);
    }
    const PbrtParam& one(const PbrtParam& p) const {
        const size_t n = p.numbers.size() + p.strings.size() + p.bools.size();
        if (n != 1)
            throw InputError(p.loc.str() + ": " + what_ + ": parameter \"" + p.name +
                             "\" takes one value, got " + std::to_string(n));
        return p;
    }
    void finish();
    const std::string& what() const { return what_; }
    const PbrtStatement& statement() const { return st_; }

  private:
    Converter& c_;
    const PbrtStatement& st_;
    const std::vector<PbrtParam>* defaults_;
    std::string what_;
    std::set<std::string> used_;
};

class Converter {
  public:
    Converter(const PbrtImportOptions& options, std::string main_dir, std::string source)
        : options_(options), main_dir_(std::move(main_dir)) {
        out_.source = std::move(source);
        base_dir_ = options.paths_relative_to.empty() ? main_dir_ : options.paths_relative_to;
        stem_ = options.output_stem.empty() ? fs::path(out_.source).stem().string()
                                            : options.output_stem;
    }

    PbrtImport run(const std::vector<PbrtStatement>& statements) {
        json& s = out_.scene;
        s["format"] = "candela/1";
        s["spectral"] = {{"min_nm", 360}, {"max_nm", 830}};
        s["render"] = {{"spp", 16}, {"max_depth", 5}, {"seed", 0}};
        s["materials"] = json::object();
        s["shapes"] = json::array();
        s["lights"] = json::array();
        // The PNG shows what pbrt-v4's own picture shows: its film value 1 (= 1 cd/m2 here) as
        // white, i.e. Candela's relative Y = 1 (683.002 x 106.857 cd/m2) 16.155 EV down.
        s["outputs"] = {{"exr", stem_ + ".exr"},
                        {"png", stem_ + ".png"},
                        {"png_exposure_EV", std::log2(683.002 * 106.856895)}};
        for (const auto& st : statements) statement(st);
        finishCamera();
        if (s["lights"].empty()) s.erase("lights");
        return std::move(out_);
    }

    // Unsupported input: once per kind (strict: an error).
    void unsupported(const std::string& kind, const PbrtLocation& loc, const std::string& what,
                     const std::string& outcome = "skipped") {
        if (options_.strict)
            throw InputError(loc.str() + ": " + what + " is not supported (--strict)");
        if (reported_.insert(kind).second)
            out_.warnings.push_back(loc.str() + ": " + what + " is not supported (" + outcome +
                                    ")");
    }

  private:
    const PbrtImportOptions& options_;
    std::string main_dir_, base_dir_, stem_;
    PbrtImport out_;
    std::set<std::string> reported_;
    GraphicsState gs_;
    std::vector<GraphicsState> stack_;
    std::vector<char> stack_kind_;  // 'A' attribute, 'T' transform
    std::map<std::string, PbrtMatrix> coordinate_systems_;
    std::map<std::string, std::string> named_materials_;  // pbrt name -> JSON name
    std::map<std::string, bool> named_interface_;
    struct TextureValue {
        json value;  // a spectrum or texture json, or null for an unsupported texture
        bool is_float = false;
    };
    std::map<std::string, TextureValue> textures_;
    std::map<std::string, ObjectDefinition> objects_;
    ObjectDefinition* current_object_ = nullptr;
    std::string current_object_name_;
    int anonymous_materials_ = 0;
    bool world_ = false;
    // Camera and film, combined at the end (the Film may follow the Camera).
    std::optional<PbrtStatement> camera_;
    PbrtMatrix camera_from_world_;
    double film_width_ = 1280, film_height_ = 720;
    PbrtLocation film_loc_;

    void at(const std::string& pointer, const PbrtLocation& loc) {
        out_.locations[pointer] = {loc.file ? *loc.file : out_.source, loc.line};
    }

    [[noreturn]] static void fail(const PbrtLocation& loc, const std::string& what) {
        throw InputError(loc.str() + ": " + what);
    }

    // ---------------------------------------------------------------- statements
    void statement(const PbrtStatement& st) {
        const std::string& k = st.keyword;
        const auto& n = st.numbers;
        if (k == "AttributeBegin" || k == "TransformBegin") {
            stack_.push_back(gs_);
            stack_kind_.push_back(k == "AttributeBegin" ? 'A' : 'T');
        } else if (k == "AttributeEnd" || k == "TransformEnd") {
            if (stack_.empty()) fail(st.loc, "unmatched " + k);
            if (k == "AttributeEnd") {
                gs_ = stack_.back();
            } else {
                gs_.ctm = stack_.back().ctm;
            }
            stack_.pop_back();
            stack_kind_.pop_back();
        } else if (k == "Identity") {
            gs_.ctm = PbrtMatrix();
        } else if (k == "Translate") {
            gs_.ctm = gs_.ctm * PbrtMatrix::translate({n[0], n[1], n[2]});
        } else if (k == "Scale") {
            gs_.ctm = gs_.ctm * PbrtMatrix::scale({n[0], n[1], n[2]});
        } else if (k == "Rotate") {
            if (Vec3(n[1], n[2], n[3]) == Vec3(0, 0, 0)) fail(st.loc, "Rotate about a zero axis");
            gs_.ctm = gs_.ctm * PbrtMatrix::rotate(n[0], {n[1], n[2], n[3]});
        } else if (k == "LookAt") {
            PbrtMatrix m;
            if (!PbrtMatrix::lookAt({n[0], n[1], n[2]}, {n[3], n[4], n[5]}, {n[6], n[7], n[8]}, &m))
                fail(st.loc,
                     "LookAt: the eye and the target coincide, or up is parallel to the "
                     "view direction");
            gs_.ctm = gs_.ctm * m;
        } else if (k == "Transform") {
            gs_.ctm = PbrtMatrix::fromColumnMajor(n.data());
        } else if (k == "ConcatTransform") {
            gs_.ctm = gs_.ctm * PbrtMatrix::fromColumnMajor(n.data());
        } else if (k == "CoordinateSystem") {
            coordinate_systems_[st.strings[0]] = gs_.ctm;
        } else if (k == "CoordSysTransform") {
            auto it = coordinate_systems_.find(st.strings[0]);
            if (it == coordinate_systems_.end())
                fail(st.loc,
                     "CoordSysTransform: no coordinate system named \"" + st.strings[0] + "\"");
            gs_.ctm = it->second;
        } else if (k == "ReverseOrientation") {
            gs_.reverse_orientation = !gs_.reverse_orientation;
        } else if (k == "WorldBegin") {
            world_ = true;
            gs_.ctm = PbrtMatrix();
            coordinate_systems_["world"] = gs_.ctm;
        } else if (k == "WorldEnd" || k == "Accelerator") {
            // pbrt-v3's WorldEnd; the accelerator does not change the picture.
        } else if (k == "TransformTimes" || k == "ActiveTransform") {
            unsupported(k, st.loc, k + " (motion blur)");
        } else if (k == "ColorSpace") {
            if (st.strings[0] != "srgb")
                unsupported("ColorSpace", st.loc,
                            "ColorSpace \"" + st.strings[0] + "\" (only srgb)");
        } else if (k == "Option") {
            unsupported("Option", st.loc, "Option");
        } else if (k == "MakeNamedMedium" || k == "MediumInterface") {
            if (k == "MediumInterface" &&
                std::all_of(st.strings.begin(), st.strings.end(),
                            [](const std::string& s) { return s.empty(); }))
                return;
            unsupported("medium", st.loc, k + " (participating media)");
        } else if (k == "Camera") {
            camera(st);
        } else if (k == "Film") {
            film(st);
        } else if (k == "Sampler") {
            sampler(st);
        } else if (k == "Integrator") {
            integrator(st);
        } else if (k == "PixelFilter") {
            Params p(*this, st, nullptr, "PixelFilter \"" + st.strings[0] + "\"");
            if (st.strings[0] != "box")
                unsupported("PixelFilter", st.loc,
                            "PixelFilter \"" + st.strings[0] + "\" (Candela's pixels are boxes)");
            else {
                p.findTyped("xradius", {"float"});
                p.findTyped("yradius", {"float"});
                p.finish();
            }
        } else if (k == "Attribute") {
            const std::string& target = st.strings[0];
            if (target != "shape" && target != "light" && target != "material" &&
                target != "medium" && target != "texture")
                fail(st.loc, "Attribute: unknown target \"" + target +
                                 "\" (known: shape, light, material, medium, texture)");
            auto& list = gs_.attributes[target];
            for (const auto& p : st.params) {
                list.erase(std::remove_if(list.begin(), list.end(),
                                          [&](const PbrtParam& q) { return q.name == p.name; }),
                           list.end());
                list.push_back(p);
            }
        } else if (k == "Material") {
            materialStatement(st);
        } else if (k == "MakeNamedMaterial") {
            makeNamedMaterial(st);
        } else if (k == "NamedMaterial") {
            auto it = named_materials_.find(st.strings[0]);
            if (it == named_materials_.end())
                fail(st.loc, "NamedMaterial: no material named \"" + st.strings[0] + "\"");
            gs_.material = it->second;
            gs_.interface_material = named_interface_[st.strings[0]];
        } else if (k == "Texture") {
            texture(st);
        } else if (k == "LightSource") {
            light(st);
        } else if (k == "AreaLightSource") {
            if (st.strings[0] != "diffuse") {
                unsupported("AreaLightSource " + st.strings[0], st.loc,
                            "AreaLightSource \"" + st.strings[0] + "\"");
                gs_.area_light.reset();
            } else {
                gs_.area_light = st;
            }
        } else if (k == "Shape") {
            if (current_object_) {
                current_object_->shapes.push_back({st, gs_});
                if (gs_.area_light)
                    unsupported("instanced area light", st.loc,
                                "an area light inside ObjectBegin (pbrt-v4 ignores it too)");
            } else {
                shape(st, gs_, gs_.ctm, true);
            }
        } else if (k == "ObjectBegin") {
            if (current_object_) fail(st.loc, "ObjectBegin inside ObjectBegin");
            if (objects_.count(st.strings[0]))
                fail(st.loc, "ObjectBegin: object \"" + st.strings[0] + "\" redefined");
            stack_.push_back(gs_);
            stack_kind_.push_back('A');
            current_object_ = &objects_[st.strings[0]];
            current_object_name_ = st.strings[0];
        } else if (k == "ObjectEnd") {
            if (!current_object_) fail(st.loc, "ObjectEnd without ObjectBegin");
            current_object_ = nullptr;
            if (!stack_.empty()) {
                gs_ = stack_.back();
                stack_.pop_back();
                stack_kind_.pop_back();
            }
        } else if (k == "ObjectInstance") {
            if (current_object_) fail(st.loc, "ObjectInstance inside ObjectBegin");
            auto it = objects_.find(st.strings[0]);
            if (it == objects_.end())
                fail(st.loc, "ObjectInstance: no object named \"" + st.strings[0] + "\"");
            for (const auto& [shape_st, state] : it->second.shapes) {
                GraphicsState g = state;
                g.area_light.reset();
                shape(shape_st, g, gs_.ctm * state.ctm, false, &st.loc);
            }
        } else {
            unsupported(k, st.loc, "statement " + k);
        }
    }

    // ---------------------------------------------------------------- camera, film, ...
    void camera(const PbrtStatement& st) {
        camera_from_world_ = gs_.ctm;
        PbrtMatrix world_from_camera;
        if (!gs_.ctm.inverse(&world_from_camera)) fail(st.loc, "Camera: the transform is singular");
        coordinate_systems_["camera"] = world_from_camera;
        if (st.strings[0] != "perspective") {
            unsupported("Camera", st.loc, "Camera \"" + st.strings[0] + "\" (only perspective)");
            camera_.reset();
            return;
        }
        camera_ = st;
    }

    void finishCamera() {
        if (!camera_) return;
        const PbrtStatement& st = *camera_;
        Params p(*this, st, nullptr, "Camera \"perspective\"");
        const double fov = p.getFloat("fov", 90);
        const double aspect = p.getFloat("frameaspectratio", film_width_ / film_height_);
        if (p.getFloat("lensradius", 0) > 0)
            unsupported("lensradius", st.loc, "Camera lensradius (depth of field)");
        p.findTyped("focaldistance", {"float"});
        if (p.find("screenwindow")) unsupported("screenwindow", st.loc, "Camera screenwindow");
        if (p.getFloat("shutteropen", 0) != 0 || p.getFloat("shutterclose", 1) != 1)
            unsupported("shutter", st.loc, "Camera shutteropen/shutterclose (exposure)");
        p.finish();
        if (!(fov > 0 && fov < 180)) fail(st.loc, "Camera: fov must be in (0, 180) degrees");
        // pbrt's fov spans the shorter image axis (the screen window is [-aspect, aspect] x
        // [-1, 1] for a wide picture); Candela's fov_deg is horizontal.
        const double half = fov * kPiValue / 360.0;
        const double fov_h =
            aspect > 1 ? 2.0 * std::atan(aspect * std::tan(half)) * 180.0 / kPiValue : fov;
        PbrtMatrix w;
        camera_from_world_.inverse(&w);
        const Vec3 from = w.point({0, 0, 0});
        const Vec3 to = w.point({0, 0, 1});
        const Vec3 up = w.vector({0, 1, 0});
        out_.scene["camera"] = {{"type", "perspective"},
                                {"from", vec(from)},
                                {"to", vec(to)},
                                {"up", vec(up)},
                                {"fov_deg", num(fov_h)},
                                {"width", num(film_width_)},
                                {"height", num(film_height_)}};
        at("/camera", st.loc);
        if (film_loc_.file) {
            at("/camera/width", film_loc_);
            at("/camera/height", film_loc_);
        }
    }

    void film(const PbrtStatement& st) {
        const std::string& type = st.strings[0];
        Params p(*this, st, nullptr, "Film \"" + type + "\"");
        if (type != "rgb" && type != "gbuffer" && type != "spectral") {
            unsupported("Film", st.loc, "Film \"" + type + "\"");
            return;
        }
        film_loc_ = st.loc;
        film_width_ = p.getInt("xresolution", 1280);
        film_height_ = p.getInt("yresolution", 720);
        if (!(film_width_ >= 1 && film_height_ >= 1 && film_width_ <= 65536 &&
              film_height_ <= 65536))
            fail(st.loc, "Film: xresolution and yresolution must be in [1, 65536]");
        p.getString("filename", "");  // Candela names its pictures after the scene
        p.getBool("savefp16", true);
        p.getFloat("diagonal", 35);
        if (p.getString("sensor", "cie1931") != "cie1931")
            unsupported("sensor", st.loc, "Film sensor other than cie1931");
        if (p.getFloat("iso", 100) != 100 || p.getFloat("whitebalance", 0) != 0)
            unsupported("iso", st.loc, "Film iso/whitebalance (Candela's pixels are radiance)");
        if (p.find("cropwindow") || p.find("pixelbounds"))
            unsupported("cropwindow", st.loc, "Film cropwindow/pixelbounds");
        if (p.find("maxcomponentvalue"))
            unsupported("maxcomponentvalue", st.loc, "Film maxcomponentvalue (clamping)");
        if (type == "spectral") {
            const double lo = p.getFloat("lambdamin", 360), hi = p.getFloat("lambdamax", 830);
            const double buckets = p.getInt("nbuckets", 16);
            if (!(hi > lo && lo > 0)) fail(st.loc, "Film: lambdamin must be below lambdamax");
            if (!(buckets >= 1)) fail(st.loc, "Film: nbuckets must be at least 1");
            out_.scene["spectral"] = {{"min_nm", num(lo)}, {"max_nm", num(hi)}};
            at("/spectral", st.loc);
            out_.scene["outputs"]["spectral_bin_nm"] = num((hi - lo) / buckets);
            at("/outputs", st.loc);
        }
        p.finish();
    }

    void sampler(const PbrtStatement& st) {
        const std::string& type = st.strings[0];
        Params p(*this, st, nullptr, "Sampler \"" + type + "\"");
        double spp = 16;
        if (type == "stratified") {
            spp = p.getInt("xsamples", 4) * p.getInt("ysamples", 4);
            p.getBool("jitter", true);
        } else {
            spp = p.getInt("pixelsamples", 16);
        }
        p.getInt("seed", 0);
        p.findTyped("randomization", {"string"});
        out_.scene["render"]["spp"] = num(spp);
        out_.scene["render"]["sampler"] = type == "independent" ? "independent" : "sobol";
        at("/render/spp", st.loc);
        at("/render/sampler", st.loc);
        p.finish();
    }

    void integrator(const PbrtStatement& st) {
        const std::string& type = st.strings[0];
        Params p(*this, st, nullptr, "Integrator \"" + type + "\"");
        static const std::set<std::string> unbiased = {"path", "volpath",   "bdpt",      "mlt",
                                                       "sppm", "lightpath", "simplepath"};
        if (!unbiased.count(type)) {
            unsupported("Integrator", st.loc,
                        "Integrator \"" + type +
                            "\" (Candela traces paths: light transport "
                            "integrators only)");
            return;
        }
        out_.scene["render"]["max_depth"] = num(p.getInt("maxdepth", 5));
        at("/render/max_depth", st.loc);
        p.findTyped("lightsampler", {"string"});
        p.getBool("regularize", false);
        p.finish();
    }

    // ---------------------------------------------------------------- spectra
    std::string resolveFile(const std::string& name, const PbrtLocation& loc) const {
        fs::path p(name);
        if (p.is_absolute()) return name;
        const fs::path dir = loc.file ? fs::path(*loc.file).parent_path() : fs::path(main_dir_);
        fs::path here = (dir.empty() ? fs::path(".") : dir) / p;
        if (fs::exists(here)) return here.lexically_normal().string();
        fs::path main = (main_dir_.empty() ? fs::path(".") : fs::path(main_dir_)) / p;
        if (fs::exists(main)) return main.lexically_normal().string();
        return here.lexically_normal().string();
    }
    std::string relativePath(const std::string& resolved) const {
        std::error_code ec;
        const fs::path base = fs::absolute(base_dir_.empty() ? "." : base_dir_, ec);
        const fs::path rel = fs::absolute(resolved, ec)
                                 .lexically_normal()
                                 .lexically_relative(base.lexically_normal());
        if (rel.empty()) return fs::absolute(resolved, ec).string();
        return rel.string();
    }

    // 2 m S(rgb / 2m) (pbrt's RGBUnboundedSpectrum / RGBIlluminantSpectrum without the
    // illuminant) at 5 nm over 360-830 nm, times `illuminant` if given.
    json rgbTable(const PbrtParam& p, const std::vector<double>& rgb, const Spectrum* illuminant) {
        const double m = std::max({rgb[0], rgb[1], rgb[2]});
        json nm = json::array(), values = json::array();
        std::optional<Spectrum> s;
        if (m > 0) {
            try {
                s = rgbToReflectance(rgb[0] / (2 * m), rgb[1] / (2 * m), rgb[2] / (2 * m));
            } catch (const InputError& e) {
                fail(p.loc, "\"" + p.name + "\": " + e.what());
            }
        }
        for (int l = 360; l <= 830; l += 5) {
            double v = s ? 2 * m * (*s)(l) : 0.0;
            if (illuminant) v *= (*illuminant)(l);
            nm.push_back(l);
            values.push_back(v);
        }
        return json{{"nm", nm}, {"values", values}};
    }

    // A spectrum-valued parameter as a Candela spectrum (and, for illuminants, the factor
    // int ybar s / (the integral pbrt normalises by), 1 but for RGB illuminants).
    json spectrum(const PbrtParam& p, SpectrumKind kind, const std::string& what,
                  double* photometric_factor = nullptr) {
        if (photometric_factor) *photometric_factor = 1.0;
        const std::string where = what + ": \"" + p.name + "\"";
        if (p.type == "float") {
            if (p.numbers.size() != 1) fail(p.loc, where + " takes one value");
            return num(p.numbers[0]);
        }
        if (p.type == "blackbody") {
            if (p.numbers.size() != 1) fail(p.loc, where + " takes one temperature");
            if (!(p.numbers[0] > 0)) fail(p.loc, where + ": the temperature must be positive");
            std::ostringstream t;
            t.precision(17);
            t << "blackbody:" << p.numbers[0];
            return t.str();
        }
        if (p.type == "rgb") {
            if (p.numbers.size() != 3) fail(p.loc, where + " takes one rgb triple");
            for (double v : p.numbers)
                if (v < 0) fail(p.loc, where + ": RGB has a negative component");
            if (kind == SpectrumKind::Albedo) {
                for (double v : p.numbers)
                    if (v > 1) fail(p.loc, where + ": RGB reflectance has a component > 1");
                return json{{"rgb", {num(p.numbers[0]), num(p.numbers[1]), num(p.numbers[2])}}};
            }
            if (kind == SpectrumKind::Unbounded) return rgbTable(p, p.numbers, nullptr);
            const Spectrum d65 = namedSpectrum("D65");
            json table = rgbTable(p, p.numbers, &d65);
            if (photometric_factor) {
                std::vector<double> nm = table["nm"].get<std::vector<double>>();
                std::vector<double> v = table["values"].get<std::vector<double>>();
                const double y = photometricIntegral(Spectrum::piecewiseLinear(nm, v, "rgb"));
                *photometric_factor = y / photometricIntegral(d65);
            }
            return table;
        }
        if (p.type == "spectrum") {
            if (!p.strings.empty()) {
                if (p.strings.size() != 1) fail(p.loc, where + " takes one spectrum");
                const std::string& name = p.strings[0];
                if (auto named = pbrtNamedSpectrum(name)) return *named;
                // Otherwise a file of wavelength-value pairs, as pbrt-v4's readSpectrumFromFile.
                const std::string path = resolveFile(name, p.loc);
                std::ifstream in(path);
                if (!in || fs::is_directory(path))
                    fail(p.loc, where + ": \"" + name +
                                    "\" is neither a pbrt-v4 named spectrum nor a readable "
                                    "spectrum file");
                std::vector<double> v;
                std::string line;
                int line_no = 0;
                while (std::getline(in, line)) {
                    ++line_no;
                    const size_t hash = line.find('#');
                    if (hash != std::string::npos) line.resize(hash);
                    for (char& c : line)
                        if (c == ',') c = ' ';
                    std::istringstream words(line);
                    std::string w;
                    while (words >> w) {
                        char* end = nullptr;
                        const double d = std::strtod(w.c_str(), &end);
                        if (end != w.c_str() + w.size() || !std::isfinite(d))
                            fail(p.loc, where + ": " + path + ":" + std::to_string(line_no) +
                                            ": not a number: \"" + w + "\"");
                        v.push_back(d);
                    }
                }
                if (v.size() < 4 || v.size() % 2)
                    fail(p.loc, where + ": " + path + " needs wavelength-value pairs");
                json nm = json::array(), values = json::array();
                for (size_t i = 0; i < v.size(); i += 2) {
                    nm.push_back(num(v[i]));
                    values.push_back(num(v[i + 1]));
                }
                return json{{"nm", nm}, {"values", values}};
            }
            json nm = json::array(), values = json::array();
            for (size_t i = 0; i + 1 < p.numbers.size(); i += 2) {
                if (i > 0 && !(p.numbers[i] > p.numbers[i - 2]))
                    fail(p.loc, where + ": wavelengths must increase");
                nm.push_back(num(p.numbers[i]));
                values.push_back(num(p.numbers[i + 1]));
            }
            if (nm.size() < 2) fail(p.loc, where + ": a spectrum needs at least two samples");
            return json{{"nm", nm}, {"values", values}};
        }
        fail(p.loc, where + " must be a float, rgb, spectrum or blackbody, got " + p.type);
    }

    // A reflectance-like parameter that may name a texture: the value, or nullopt if absent.
    std::optional<json> spectrumOrTexture(Params& params, const std::string& name,
                                          SpectrumKind kind) {
        const PbrtParam* p =
            params.findTyped(name, {"float", "rgb", "spectrum", "blackbody", "texture"});
        if (!p) return std::nullopt;
        if (p->type != "texture") return spectrum(*p, kind, params.what());
        const std::string& tex = params.one(*p).strings[0];
        auto it = textures_.find(tex);
        if (it == textures_.end())
            fail(p->loc, params.what() + ": no texture named \"" + tex + "\"");
        if (it->second.is_float)
            fail(p->loc, params.what() + ": \"" + name + "\" needs a spectrum texture, \"" + tex +
                             "\" is a float texture");
        if (it->second.value.is_null()) {
            unsupported("texture use " + tex, p->loc,
                        params.what() + ": texture \"" + tex + "\" (its kind is not supported)");
            return std::nullopt;
        }
        return it->second.value;
    }

    // ---------------------------------------------------------------- textures
    void texture(const PbrtStatement& st) {
        const std::string& name = st.strings[0];
        const std::string& type = st.strings[1];
        const std::string& cls = st.strings[2];
        Params p(*this, st, attributes("texture"), "Texture \"" + name + "\"");
        if (type != "spectrum" && type != "float" && type != "color")
            fail(st.loc, "Texture \"" + name +
                             "\": type must be \"spectrum\" or \"float\", got \"" + type + "\"");
        TextureValue tv;
        tv.is_float = type == "float";
        if (tv.is_float) {
            unsupported("float texture", st.loc, "Texture of type \"float\" (roughness etc.)");
            textures_[name] = tv;
            return;
        }
        if (cls == "imagemap") {
            const std::string file = p.getString("filename", "");
            if (file.empty()) fail(st.loc, "Texture \"" + name + "\": imagemap needs a filename");
            const std::string path = resolveFile(file, st.loc);
            try {
                readImageFile(path);
            } catch (const std::exception& e) {
                fail(st.loc,
                     "Texture \"" + name + "\": cannot read image \"" + file + "\": " + e.what());
            }
            std::string ext = fs::path(file).extension().string();
            std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
            const bool eight_bit =
                ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".tga" || ext == ".bmp";
            std::string encoding = p.getString("encoding", eight_bit ? "sRGB" : "linear");
            if (encoding != "sRGB" && encoding != "linear") {
                unsupported("texture encoding", st.loc,
                            "Texture encoding \"" + encoding + "\" (sRGB or linear only)");
                encoding = "sRGB";
            }
            if (p.getFloat("scale", 1) != 1)
                unsupported("texture scale", st.loc, "imagemap \"scale\" other than 1");
            if (p.getBool("invert", false))
                unsupported("texture invert", st.loc, "imagemap invert");
            const std::string wrap = p.getString("wrap", "repeat");
            if (wrap != "repeat")
                unsupported("texture wrap", st.loc, "imagemap wrap other than repeat");
            p.getString("filter", "bilinear");
            p.getFloat("maxanisotropy", 8);
            if (p.find("mapping") && p.getString("mapping", "uv") != "uv")
                unsupported("texture mapping", st.loc, "texture mapping other than uv");
            if (p.getFloat("uscale", 1) != 1 || p.getFloat("vscale", 1) != 1 ||
                p.getFloat("udelta", 0) != 0 || p.getFloat("vdelta", 0) != 0)
                unsupported("uv transform", st.loc, "texture uscale/vscale/udelta/vdelta");
            tv.value = {{"texture", relativePath(path)}, {"encoding", encoding}};
        } else if (cls == "constant") {
            const PbrtParam* v = p.findTyped("value", {"float", "rgb", "spectrum", "blackbody"});
            tv.value = v ? spectrum(*v, SpectrumKind::Albedo, p.what()) : json(1);
        } else if (cls == "scale") {
            // tex x scale: representable when both are plain numbers.
            auto tex = spectrumOrTexture(p, "tex", SpectrumKind::Albedo);
            auto sc = spectrumOrTexture(p, "scale", SpectrumKind::Albedo);
            const json a = tex ? *tex : json(1), b = sc ? *sc : json(1);
            if (a.is_number() && b.is_number())
                tv.value = num(a.get<double>() * b.get<double>());
            else if (b.is_number() && b.get<double>() == 1)
                tv.value = a;
            else if (a.is_number() && a.get<double>() == 1)
                tv.value = b;
            else
                unsupported("scale texture", st.loc, "a \"scale\" texture of non-constant values");
        } else {
            unsupported("texture " + cls, st.loc, "Texture class \"" + cls + "\"");
            textures_[name] = tv;
            return;
        }
        textures_[name] = tv;
        p.finish();
    }

    const std::vector<PbrtParam>* attributes(const std::string& target) const {
        auto it = gs_.attributes.find(target);
        return it == gs_.attributes.end() ? nullptr : &it->second;
    }

    // ---------------------------------------------------------------- materials
    // pbrt's roughness parameters as Candela's GGX alpha: number or [alpha_u, alpha_v].
    std::optional<json> roughness(Params& p, bool isotropic_only) {
        const bool remap = p.getBool("remaproughness", true);
        auto get = [&](const char* n) -> std::optional<double> {
            const PbrtParam* q = p.findTyped(n, {"float", "texture"});
            if (!q) return std::nullopt;
            if (q->type == "texture") {
                unsupported("roughness texture", q->loc, p.what() + ": a roughness texture");
                return std::nullopt;
            }
            return p.one(*q).numbers[0];
        };
        const std::optional<double> r = get("roughness");
        std::optional<double> u = get("uroughness"), v = get("vroughness");
        if (!u) u = r;
        if (!v) v = r;
        const double ru = u.value_or(0), rv = v.value_or(0);
        if (ru < 0 || rv < 0)
            fail(p.statement().loc, p.what() + ": roughness must not be negative");
        const double au = remap ? std::sqrt(ru) : ru, av = remap ? std::sqrt(rv) : rv;
        if (au == 0 && av == 0) return std::nullopt;
        if (au > 1 || av > 1) {
            unsupported("roughness > 1", p.statement().loc, p.what() + ": a GGX alpha above 1",
                        "clamped to 1");
        }
        const double cu = std::min(au, 1.0), cv = std::min(av, 1.0);
        if (cu == cv || isotropic_only) {
            if (cu != cv)
                unsupported("anisotropic coating", p.statement().loc,
                            p.what() + ": anisotropic roughness of a coating", "uroughness used");
            return num(cu);
        }
        return json::array({num(cu), num(cv)});
    }

    json eta(Params& p, double fallback) {
        const PbrtParam* e = p.findTyped("eta", {"float", "spectrum", "texture"});
        if (!e) return num(fallback);
        if (e->type == "texture") {
            unsupported("eta texture", e->loc, p.what() + ": an eta texture");
            return num(fallback);
        }
        return spectrum(*e, SpectrumKind::Unbounded, p.what());
    }

    // The Candela material for a pbrt Material/MakeNamedMaterial; nullopt for "interface".
    std::optional<json> material(const PbrtStatement& st, const std::string& type,
                                 const std::string& what) {
        Params p(*this, st, attributes("material"), what);
        if (st.keyword == "MakeNamedMaterial") p.find("type");
        json m;
        if (type == "interface" || type == "" || type == "none") {
            p.finish();
            return std::nullopt;
        }
        if (p.find("displacement")) unsupported("displacement", st.loc, what + ": displacement");
        if (p.find("normalmap")) unsupported("normalmap", st.loc, what + ": normalmap");
        if (type == "diffuse") {
            m = {{"type", "diffuse"},
                 {"albedo",
                  spectrumOrTexture(p, "reflectance", SpectrumKind::Albedo).value_or(num(0.5))}};
        } else if (type == "conductor") {
            m = {{"type", "conductor"}};
            const PbrtParam* refl = p.find("reflectance");
            if (refl && (p.find("eta") || p.find("k")))
                fail(st.loc, what + ": give either reflectance or eta and k");
            if (refl) {
                // pbrt-v4: eta = 1, k = 2 sqrt(r) / sqrt(1 - r), r clamped to [0, 0.9999].
                const PbrtParam* r =
                    p.findTyped("reflectance", {"float", "rgb", "spectrum", "texture"});
                if (r->type == "texture") {
                    unsupported("conductor reflectance texture", r->loc,
                                what + ": a reflectance texture on a conductor");
                } else {
                    const json rj = spectrum(*r, SpectrumKind::Albedo, what);
                    std::optional<Spectrum> rs;
                    if (rj.is_number())
                        rs = Spectrum::constant(rj.get<double>());
                    else if (rj.contains("rgb"))
                        rs = rgbToReflectance(rj["rgb"][0], rj["rgb"][1], rj["rgb"][2]);
                    else
                        rs = Spectrum::piecewiseLinear(rj["nm"].get<std::vector<double>>(),
                                                       rj["values"].get<std::vector<double>>(),
                                                       "reflectance");
                    json nm = json::array(), kv = json::array();
                    for (int l = 360; l <= 830; l += 5) {
                        const double c = std::clamp((*rs)(l), 0.0, 0.9999);
                        nm.push_back(l);
                        kv.push_back(2 * std::sqrt(c) / std::sqrt(1 - c));
                    }
                    m["eta"] = 1;
                    m["k"] = {{"nm", nm}, {"values", kv}};
                }
            } else {
                const PbrtParam* e = p.findTyped("eta", {"float", "spectrum", "rgb", "texture"});
                const PbrtParam* k = p.findTyped("k", {"float", "spectrum", "rgb", "texture"});
                auto value = [&](const PbrtParam* q, const char* fallback) -> json {
                    if (!q) return *pbrtNamedSpectrum(fallback);
                    if (q->type == "texture") {
                        unsupported("conductor texture", q->loc, what + ": an eta/k texture");
                        return *pbrtNamedSpectrum(fallback);
                    }
                    return spectrum(*q, SpectrumKind::Unbounded, what);
                };
                m["eta"] = value(e, "metal-Cu-eta");
                m["k"] = value(k, "metal-Cu-k");
            }
            if (auto r = roughness(p, false)) m["roughness"] = *r;
        } else if (type == "dielectric") {
            m = {{"type", "dielectric"}, {"ior", eta(p, 1.5)}};
            if (auto r = roughness(p, false)) m["roughness"] = *r;
        } else if (type == "thindielectric") {
            // No absorption in pbrt's thin dielectric: the thickness changes nothing.
            m = {{"type", "thin_dielectric"}, {"ior", eta(p, 1.5)}, {"thickness_mm", 1}};
        } else if (type == "coateddiffuse") {
            m = {{"type", "coated_diffuse"},
                 {"albedo",
                  spectrumOrTexture(p, "reflectance", SpectrumKind::Albedo).value_or(num(0.5))},
                 {"ior", eta(p, 1.5)}};
            if (m["ior"].is_object())
                unsupported("coating dispersion", st.loc, what + ": a spectral coating eta");
            if (auto r = roughness(p, true)) m["roughness"] = *r;
            // pbrt's layered BSDF: a layer of optical depth `thickness` and albedo `albedo`
            // between coating and base, sampled stochastically; Candela's coating has none.
            if (p.find("albedo")) unsupported("coating albedo", st.loc, what + ": coating albedo");
            p.findTyped("thickness", {"float"});
            p.getInt("maxdepth", 10);
            p.getInt("nsamples", 1);
            p.findTyped("g", {"float"});
        } else {
            unsupported("material " + type, st.loc, "Material \"" + type + "\"",
                        "replaced by a diffuse of its reflectance or 0.5");
            json albedo = num(0.5);
            const PbrtParam* r = p.find("reflectance");
            if (r && r->type != "texture") {
                try {
                    albedo = spectrum(*r, SpectrumKind::Albedo, what);
                } catch (const InputError&) {
                    albedo = num(0.5);
                }
            }
            return json{{"type", "diffuse"}, {"albedo", albedo}};
        }
        p.finish();
        return m;
    }

    std::string addMaterial(const std::string& wanted, const json& m, const PbrtStatement& st) {
        std::string name = wanted;
        while (out_.scene["materials"].contains(name))
            name = wanted + "_" + std::to_string(++anonymous_materials_);
        out_.scene["materials"][name] = m;
        at("/materials/" + pointerSegment(name), st.loc);
        return name;
    }

    void materialStatement(const PbrtStatement& st) {
        auto m = material(st, st.strings[0], "Material \"" + st.strings[0] + "\"");
        gs_.interface_material = !m;
        gs_.material =
            m ? addMaterial("material_" + std::to_string(++anonymous_materials_), *m, st) : "";
    }

    void makeNamedMaterial(const PbrtStatement& st) {
        const std::string& name = st.strings[0];
        if (named_materials_.count(name))
            fail(st.loc, "MakeNamedMaterial: \"" + name + "\" redefined");
        std::string type;
        for (const auto& p : st.params)
            if (p.name == "type") {
                if (p.type != "string" || p.strings.size() != 1)
                    fail(p.loc, "MakeNamedMaterial \"" + name + "\": \"type\" must be one string");
                type = p.strings[0];
            }
        if (type.empty()) fail(st.loc, "MakeNamedMaterial \"" + name + "\": needs \"string type\"");
        auto m = material(st, type, "MakeNamedMaterial \"" + name + "\"");
        named_interface_[name] = !m;
        named_materials_[name] = m ? addMaterial(name, *m, st) : "";
    }

    std::string currentMaterial(const PbrtStatement& st) {
        if (!gs_.material.empty()) return gs_.material;
        if (!out_.scene["materials"].contains("pbrt_default")) {
            out_.scene["materials"]["pbrt_default"] = {{"type", "diffuse"}, {"albedo", 0.5}};
            at("/materials/pbrt_default", st.loc);
        }
        return "pbrt_default";
    }

    // ---------------------------------------------------------------- lights
    json lightSpectrum(Params& p, const char* name, double* factor) {
        const PbrtParam* s = p.findTyped(name, {"rgb", "spectrum", "blackbody"});
        *factor = 1.0;
        if (!s) return "D65";  // the colour space's illuminant (sRGB: D65)
        json j = spectrum(*s, SpectrumKind::Illuminant, p.what(), factor);
        if (j.is_number()) fail(s->loc, p.what() + ": \"" + name + "\" must be a spectrum");
        return j;
    }

    void light(const PbrtStatement& st) {
        const std::string& type = st.strings[0];
        Params p(*this, st, attributes("light"), "LightSource \"" + type + "\"");
        const double scale = p.getFloat("scale", 1);
        json l;
        double f = 1;
        if (type == "point") {
            json s = lightSpectrum(p, "I", &f);
            const double power = p.getFloat("power", -1);
            const Vec3 from = p.getPoint("from").value_or(Vec3(0, 0, 0));
            const double cd = scale * f * (power > 0 ? power / (4 * kPiValue) : 1.0);
            l = {{"type", "point"},
                 {"position", vec(gs_.ctm.point(from))},
                 {"spectrum", s},
                 {"intensity", {{"value", num(cd)}, {"unit", "cd"}}}};
        } else if (type == "spot") {
            json s = lightSpectrum(p, "I", &f);
            const double power = p.getFloat("power", -1);
            const double cone = p.getFloat("coneangle", 30),
                         delta = p.getFloat("conedeltaangle", 5);
            const Vec3 from = p.getPoint("from").value_or(Vec3(0, 0, 0));
            const Vec3 to = p.getPoint("to").value_or(Vec3(0, 0, 1));
            if (length(to - from) == 0) fail(st.loc, p.what() + ": from and to coincide");
            const double cos_end = std::cos(cone * kPiValue / 180),
                         cos_start = std::cos((cone - delta) * kPiValue / 180);
            const double k_e = 2 * kPiValue * ((1 - cos_start) + (cos_start - cos_end) / 2);
            const double cd = scale * f * (power > 0 ? power / k_e : 1.0);
            l = {{"type", "spot"},
                 {"position", vec(gs_.ctm.point(from))},
                 {"direction", vec(normalize(gs_.ctm.vector(to - from)))},
                 {"cone_deg", num(std::max(cone - delta, 1e-6))},
                 {"falloff_deg", num(cone)},
                 {"spectrum", s},
                 {"intensity", {{"value", num(cd)}, {"unit", "cd"}}}};
        } else if (type == "distant") {
            json s = lightSpectrum(p, "L", &f);
            const double e = p.getFloat("illuminance", -1);
            const Vec3 from = p.getPoint("from").value_or(Vec3(0, 0, 0));
            const Vec3 to = p.getPoint("to").value_or(Vec3(0, 0, 1));
            if (length(to - from) == 0) fail(st.loc, p.what() + ": from and to coincide");
            l = {{"type", "distant"},
                 {"direction", vec(normalize(gs_.ctm.vector(to - from)))},
                 {"spectrum", s},
                 {"irradiance", {{"value", num(scale * f * (e > 0 ? e : 1.0))}, {"unit", "lx"}}}};
        } else if (type == "infinite") {
            if (p.find("filename") && !p.getString("filename", "").empty()) {
                unsupported(
                    "image infinite", st.loc,
                    "LightSource \"infinite\" with an image (no environment maps in Candela)");
                return;
            }
            if (p.find("portal")) unsupported("portal", st.loc, "infinite light portal");
            json s = lightSpectrum(p, "L", &f);
            const double e = p.getFloat("illuminance", -1);
            l = {{"type", "dome"},
                 {"spectrum", s},
                 {"radiance",
                  {{"value", num(scale * f * (e > 0 ? e / kPiValue : 1.0))}, {"unit", "cd/m2"}}}};
        } else {
            unsupported("light " + type, st.loc, "LightSource \"" + type + "\"");
            return;
        }
        p.finish();
        const size_t i = out_.scene["lights"].size();
        out_.scene["lights"].push_back(l);
        at("/lights/" + std::to_string(i), st.loc);
    }

    // The area light's emission for a pbrt shape of area A (per triangle for meshes; NaN: not
    // known, `power` ignored and reported).
    std::optional<json> emission(const GraphicsState& g, double area_m2) {
        if (!g.area_light) return std::nullopt;
        const PbrtStatement& st = *g.area_light;
        Params p(*this, st, nullptr, "AreaLightSource \"diffuse\"");
        double f = 1;
        json s = lightSpectrum(p, "L", &f);
        const double scale = p.getFloat("scale", 1);
        const bool two_sided = p.getBool("twosided", false);
        const double power = p.getFloat("power", -1);
        if (p.find("filename")) unsupported("emission image", st.loc, "an area light image");
        double nits = scale * f;
        if (power > 0 && std::isfinite(area_m2))
            nits *= power / ((two_sided ? 2 : 1) * area_m2 * kPiValue);
        p.finish();
        json e = {{"spectrum", s}, {"radiance", {{"value", num(nits)}, {"unit", "cd/m2"}}}};
        if (two_sided) e["two_sided"] = true;
        return e;
    }

    // ---------------------------------------------------------------- shapes
    void addShape(json shape, const GraphicsState& g, const PbrtStatement& st, double area_m2,
                  const PbrtLocation* instance_loc) {
        shape["material"] = currentMaterialFor(g, st);
        const size_t i = out_.scene["shapes"].size();
        const std::string ptr = "/shapes/" + std::to_string(i);
        if (auto e = emission(g, area_m2)) {
            shape["emission"] = *e;
            at(ptr + "/emission", g.area_light->loc);
        }
        out_.scene["shapes"].push_back(shape);
        at(ptr, instance_loc ? *instance_loc : st.loc);
        if (instance_loc) at(ptr + "/type", st.loc);
    }

    std::string currentMaterialFor(const GraphicsState& g, const PbrtStatement& st) {
        if (!g.material.empty()) return g.material;
        return currentMaterial(st);
    }

    // The similarity factor of a transform's 3x3 part (orthogonal columns of equal length), or
    // nullopt.
    static std::optional<double> uniformScale(const PbrtMatrix& m) {
        const Vec3 c0 = m.vector({1, 0, 0}), c1 = m.vector({0, 1, 0}), c2 = m.vector({0, 0, 1});
        const double s = length(c0);
        const double tol = 1e-9 * std::max(s, 1e-300);
        if (std::abs(length(c1) - s) > tol || std::abs(length(c2) - s) > tol) return std::nullopt;
        if (std::abs(dot(c0, c1)) > tol * s || std::abs(dot(c0, c2)) > tol * s ||
            std::abs(dot(c1, c2)) > tol * s)
            return std::nullopt;
        if (!(s > 0)) return std::nullopt;
        return s;
    }

    std::vector<Vec3> points(Params& p, const char* name, bool required) {
        const PbrtParam* q = p.findTyped(name, {"point"});
        std::vector<Vec3> v;
        if (!q) {
            if (required) fail(p.statement().loc, p.what() + ": needs \"point3 " + name + "\"");
            return v;
        }
        for (size_t i = 0; i + 2 < q->numbers.size(); i += 3)
            v.emplace_back(q->numbers[i], q->numbers[i + 1], q->numbers[i + 2]);
        return v;
    }

    std::vector<int> indices(Params& p, size_t vertex_count, int per, bool allow_implicit) {
        const PbrtParam* q = p.findTyped("indices", {"integer"});
        std::vector<int> idx;
        if (!q) {
            if (allow_implicit && vertex_count == static_cast<size_t>(per)) {
                for (int i = 0; i < per; ++i) idx.push_back(i);
                return idx;
            }
            fail(p.statement().loc, p.what() + ": needs \"integer indices\"");
        }
        if (q->numbers.empty() || q->numbers.size() % per)
            fail(q->loc,
                 p.what() + ": \"indices\" needs a multiple of " + std::to_string(per) + " values");
        for (double d : q->numbers) {
            if (d < 0 || d >= static_cast<double>(vertex_count))
                fail(q->loc, p.what() + ": index " + num(d).dump() + " is out of range (" +
                                 std::to_string(vertex_count) + " vertices)");
            idx.push_back(static_cast<int>(d));
        }
        return idx;
    }

    // Two triangles (a, b, c), (a', b', c') that form a parallelogram, as a rectangle whose
    // normal edge_u x edge_v is `normal`'s side; nullopt otherwise.
    static std::optional<json> rectangleOf(const Vec3& o, const Vec3& eu, const Vec3& ev,
                                           const Vec3& want_normal) {
        const Vec3 n = cross(eu, ev);
        if (!(length(n) > 0)) return std::nullopt;
        if (dot(n, want_normal) >= 0)
            return json{{"type", "rectangle"},
                        {"origin", vec(o)},
                        {"edge_u", vec(eu)},
                        {"edge_v", vec(ev)}};
        return json{
            {"type", "rectangle"}, {"origin", vec(o)}, {"edge_u", vec(ev)}, {"edge_v", vec(eu)}};
    }

    void triangles(Params& p, const PbrtStatement& st, const GraphicsState& g, const PbrtMatrix& m,
                   std::vector<Vec3> P, std::vector<int> idx, const std::vector<double>& uv,
                   std::vector<Vec3> N, const PbrtLocation* instance_loc) {
        for (Vec3& v : P) v = m.point(v);
        for (Vec3& n : N) n = normalize(m.normal(n));
        const bool flip = g.reverse_orientation != m.swapsHandedness();
        // pbrt's face normal: cross(p1 - p0, p2 - p0), flipped by ReverseOrientation xor a
        // handedness-swapping transform, or turned to the side of the shading normals if given.
        auto faceNormal = [&](size_t t) {
            const Vec3 a = P[idx[3 * t]], b = P[idx[3 * t + 1]], c = P[idx[3 * t + 2]];
            Vec3 n = cross(b - a, c - a);
            if (!N.empty()) {
                const Vec3 ns = N[idx[3 * t]] + N[idx[3 * t + 1]] + N[idx[3 * t + 2]];
                if (dot(n, ns) < 0) n = -n;
            } else if (flip) {
                n = -n;
            }
            return n;
        };
        const size_t ntri = idx.size() / 3;
        std::vector<double> areas(ntri);
        for (size_t t = 0; t < ntri; ++t) areas[t] = 0.5 * length(faceNormal(t));
        // A quad of two triangles that is a parallelogram: Candela's rectangle (exact, and
        // sampled as a rectangle), unless its UVs matter (a textured material).
        const bool textured = materialIsTextured(g);
        if (ntri == 2 && !(textured && !uv.empty())) {
            std::vector<int> a(idx.begin(), idx.begin() + 3), b(idx.begin() + 3, idx.end());
            int x = -1, y = -1;
            for (int i = 0; i < 3; ++i)
                if (std::find(b.begin(), b.end(), a[i]) == b.end()) x = i;
            for (int i = 0; i < 3; ++i)
                if (std::find(a.begin(), a.end(), b[i]) == a.end()) y = b[i];
            if (x >= 0 && y >= 0) {
                const Vec3 px = P[a[x]], s1 = P[a[(x + 1) % 3]], s2 = P[a[(x + 2) % 3]], py = P[y];
                const Vec3 n0 = faceNormal(0), n1 = faceNormal(1);
                const double size = std::max({length(s1 - px), length(s2 - px), 1e-300});
                if (length(px + py - s1 - s2) <= 1e-9 * size && dot(n0, n1) > 0) {
                    if (auto r = rectangleOf(px, s1 - px, s2 - px, n0)) {
                        // pbrt's area light power is per triangle: each has half the area.
                        addShape(*r, g, st, areas[0], instance_loc);
                        return;
                    }
                }
            }
        }
        // A general mesh, wound so that Candela's normal (counter-clockwise) is pbrt's.
        auto meshJson = [&](const std::vector<size_t>& tris) {
            json positions = json::array(), ind = json::array(), uvs = json::array(),
                 normals = json::array();
            std::map<int, int> remap;
            auto vertex = [&](int v) {
                auto it = remap.find(v);
                if (it != remap.end()) return it->second;
                const int k = static_cast<int>(remap.size());
                remap[v] = k;
                for (double c : {P[v].x, P[v].y, P[v].z}) positions.push_back(num(c));
                if (!uv.empty()) {
                    uvs.push_back(num(uv[2 * v]));
                    uvs.push_back(num(uv[2 * v + 1]));
                }
                if (!N.empty())
                    for (double c : {N[v].x, N[v].y, N[v].z}) normals.push_back(num(c));
                return k;
            };
            for (size_t t : tris) {
                int i0 = idx[3 * t], i1 = idx[3 * t + 1], i2 = idx[3 * t + 2];
                const Vec3 geometric = cross(P[i1] - P[i0], P[i2] - P[i0]);
                if (dot(geometric, faceNormal(t)) < 0) std::swap(i1, i2);
                ind.push_back(vertex(i0));
                ind.push_back(vertex(i1));
                ind.push_back(vertex(i2));
            }
            json mesh = {{"type", "mesh"}, {"positions", positions}, {"indices", ind}};
            if (!uv.empty()) mesh["uv"] = uvs;
            if (!N.empty()) mesh["normals"] = normals;
            return mesh;
        };
        bool equal_areas = true;
        for (size_t t = 1; t < ntri; ++t)
            equal_areas = equal_areas && std::abs(areas[t] - areas[0]) <= 1e-9 * areas[0];
        const bool per_triangle = g.area_light && hasPower(*g.area_light) && !equal_areas;
        if (per_triangle) {
            for (size_t t = 0; t < ntri; ++t)
                addShape(meshJson({t}), g, st, areas[t], instance_loc);
            return;
        }
        std::vector<size_t> all(ntri);
        for (size_t t = 0; t < ntri; ++t) all[t] = t;
        addShape(meshJson(all), g, st, ntri ? areas[0] : 1.0, instance_loc);
        (void)p;
    }

    static bool hasPower(const PbrtStatement& st) {
        for (const auto& p : st.params)
            if (p.name == "power" && !p.numbers.empty() && p.numbers[0] > 0) return true;
        return false;
    }

    bool materialIsTextured(const GraphicsState& g) const {
        if (g.material.empty()) return false;
        const json& m = out_.scene["materials"][g.material];
        return m.contains("albedo") && m["albedo"].is_object() && m["albedo"].contains("texture");
    }

    void shape(const PbrtStatement& st, const GraphicsState& g, const PbrtMatrix& m,
               bool allow_light, const PbrtLocation* instance_loc = nullptr) {
        const std::string& type = st.strings[0];
        Params p(*this, st, attributes("shape"), "Shape \"" + type + "\"");
        GraphicsState state = g;
        if (!allow_light) state.area_light.reset();
        if (state.interface_material) {
            unsupported("interface", st.loc,
                        "a shape with the \"interface\" material (a medium "
                        "boundary; no surface)");
            return;
        }
        if (p.find("alpha")) unsupported("alpha", st.loc, p.what() + ": alpha (cut-outs)");
        if (type == "sphere") {
            const double r = p.getFloat("radius", 1);
            if (p.getFloat("zmin", -r) != -r || p.getFloat("zmax", r) != r ||
                p.getFloat("phimax", 360) != 360)
                unsupported("partial sphere", st.loc, "a partial sphere (zmin/zmax/phimax)",
                            "drawn whole");
            auto s = uniformScale(m);
            if (!s) {
                unsupported("sphere transform", st.loc,
                            "a sphere under a non-uniform scale or shear",
                            "drawn with the mean scale");
                s = std::cbrt(std::abs(m.det3()));
            }
            const double radius = r * *s;
            json j = {
                {"type", "sphere"}, {"center", vec(m.point({0, 0, 0}))}, {"radius", num(radius)}};
            if (state.reverse_orientation) j["inside"] = true;
            p.finish();
            addShape(j, state, st, 4 * kPiValue * radius * radius, instance_loc);
        } else if (type == "disk") {
            const double h = p.getFloat("height", 0), r = p.getFloat("radius", 1);
            if (p.getFloat("innerradius", 0) != 0 || p.getFloat("phimax", 360) != 360)
                unsupported("partial disk", st.loc, "an annulus or partial disk", "drawn whole");
            auto s = uniformScale(m);
            if (!s) {
                unsupported("disk transform", st.loc, "a disk under a non-uniform scale or shear",
                            "drawn with the mean scale");
                s = std::cbrt(std::abs(m.det3()));
            }
            Vec3 n = normalize(m.normal({0, 0, 1}));
            if (state.reverse_orientation) n = -n;
            const double radius = r * *s;
            json j = {{"type", "disk"},
                      {"center", vec(m.point({0, 0, h}))},
                      {"normal", vec(n)},
                      {"radius", num(radius)}};
            p.finish();
            addShape(j, state, st, kPiValue * radius * radius, instance_loc);
        } else if (type == "trianglemesh") {
            std::vector<Vec3> P = points(p, "P", true);
            std::vector<int> idx = indices(p, P.size(), 3, true);
            std::vector<double> uv = texcoords(p, P.size());
            std::vector<Vec3> N = normals(p, P.size());
            if (p.find("S")) unsupported("tangents", st.loc, p.what() + ": tangents S");
            p.findTyped("faceIndices", {"integer"});
            p.finish();
            triangles(p, st, state, m, std::move(P), std::move(idx), uv, std::move(N),
                      instance_loc);
        } else if (type == "bilinearmesh") {
            std::vector<Vec3> P = points(p, "P", true);
            std::vector<int> idx = indices(p, P.size(), 4, true);
            std::vector<double> uv = texcoords(p, P.size());
            std::vector<Vec3> N = normals(p, P.size());
            p.finish();
            const bool flip = state.reverse_orientation != m.swapsHandedness();
            for (size_t q = 0; q < idx.size() / 4; ++q) {
                const int i00 = idx[4 * q], i10 = idx[4 * q + 1], i01 = idx[4 * q + 2],
                          i11 = idx[4 * q + 3];
                const Vec3 p00 = m.point(P[i00]), p10 = m.point(P[i10]), p01 = m.point(P[i01]),
                           p11 = m.point(P[i11]);
                const Vec3 eu = p10 - p00, ev = p01 - p00;
                Vec3 n = cross(eu, ev);
                if (flip) n = -n;
                const double size = std::max({length(eu), length(ev), 1e-300});
                const bool textured = materialIsTextured(state) && !uv.empty();
                if (!textured && N.empty() && length(p00 + p11 - p10 - p01) <= 1e-9 * size) {
                    if (auto r = rectangleOf(p00, eu, ev, n)) {
                        addShape(*r, state, st, length(cross(eu, ev)), instance_loc);
                        continue;
                    }
                }
                if (length(p00 + p11 - p10 - p01) > 1e-9 * size)
                    unsupported("curved bilinear", st.loc, "a non-planar bilinear patch",
                                "approximated by two triangles");
                std::vector<int> tri = {i00, i10, i11, i00, i11, i01};
                triangles(p, st, state, m, P, tri, uv, N, instance_loc);
            }
        } else if (type == "plymesh") {
            const std::string file = p.getString("filename", "");
            if (file.empty()) fail(st.loc, p.what() + ": needs \"string filename\"");
            const std::string path = resolveFile(file, st.loc);
            std::ifstream in(path);
            if (!in || fs::is_directory(path))
                fail(st.loc, p.what() + ": cannot read mesh file \"" + file + "\"");
            if (p.find("displacement")) unsupported("displacement", st.loc, "plymesh displacement");
            p.findTyped("edgelength", {"float"});
            p.finish();
            if (state.reverse_orientation != m.swapsHandedness())
                unsupported("ply orientation", st.loc,
                            "ReverseOrientation or a mirroring transform on a plymesh");
            if (state.area_light && hasPower(*state.area_light))
                unsupported("ply power", st.loc,
                            "\"power\" on an area-light plymesh (its triangle areas are not read "
                            "here; scale only)");
            json matrix = json::array();
            for (int r = 0; r < 4; ++r)
                for (int c = 0; c < 4; ++c) matrix.push_back(num(m.m[r][c]));
            json j = {{"type", "mesh"},
                      {"file", relativePath(path)},
                      {"transform", {{"matrix", matrix}}}};
            addShape(j, state, st, std::nan(""), instance_loc);
        } else {
            unsupported("shape " + type, st.loc, "Shape \"" + type + "\"");
        }
    }

    std::vector<double> texcoords(Params& p, size_t n) {
        const PbrtParam* q = p.findTyped("uv", {"point2", "float"});
        if (!q) q = p.findTyped("st", {"point2", "float"});
        if (!q) return {};
        if (q->numbers.size() != 2 * n)
            fail(q->loc, p.what() + ": \"" + q->name + "\" needs one point2 per vertex");
        return q->numbers;
    }
    std::vector<Vec3> normals(Params& p, size_t n) {
        const PbrtParam* q = p.findTyped("N", {"normal"});
        if (!q) return {};
        if (q->numbers.size() != 3 * n)
            fail(q->loc, p.what() + ": \"N\" needs one normal per vertex");
        std::vector<Vec3> v;
        for (size_t i = 0; i < n; ++i) {
            v.emplace_back(q->numbers[3 * i], q->numbers[3 * i + 1], q->numbers[3 * i + 2]);
            if (length(v.back()) == 0) fail(q->loc, p.what() + ": a zero normal in \"N\"");
        }
        return v;
    }

    friend class Params;
};

void Params::finish() {
    for (const auto& p : st_.params)
        if (!used_.count(p.name))
            c_.unsupported(what_ + " " + p.name, p.loc, what_ + ": parameter \"" + p.name + "\"");
}

}  // namespace

bool isPbrtScenePath(const std::string& path) {
    std::string ext = fs::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
    return ext == ".pbrt";
}

PbrtImport importPbrtFile(const std::string& path, const PbrtImportOptions& options) {
    const std::vector<PbrtStatement> statements = parsePbrtFile(path);
    const std::string dir = fs::path(path).parent_path().string();
    return Converter(options, dir.empty() ? "." : dir, path).run(statements);
}

PbrtImport importPbrtText(const std::string& text, const std::string& source,
                          const std::string& dir, const PbrtImportOptions& options) {
    const std::vector<PbrtStatement> statements = parsePbrtText(text, source, dir);
    return Converter(options, dir.empty() ? "." : dir, source).run(statements);
}

}  // namespace candela
