#include "scene_io/pbrt_scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>

#include "scene_io/pbrt_converter.h"
#include "spectral/constants.h"
#include "spectral/error.h"

namespace candela::pbrt_import {

namespace fs = std::filesystem;

PbrtImport Converter::run(const std::vector<PbrtStatement>& statements) {
    json& s = out_.scene;
    s["format"] = "candela/1";
    s["spectral"] = {{"min_nm", 360}, {"max_nm", 830}};
    s["render"] = {{"spp", 16}, {"max_depth", 5}, {"seed", 0}};
    s["materials"] = json::object();
    s["shapes"] = json::array();
    s["lights"] = json::array();
    // The PNG shows what pbrt-v4's own picture shows: its film value 1 (= 1 cd/m2 here) as
    // white, i.e. Candela's relative Y = 1 (683.002 x 106.857 cd/m2) 16.155 EV down.
    s["outputs"] = {
        {"exr", stem_ + ".exr"},
        {"png", stem_ + ".png"},
        {"png_exposure_EV", std::log2(kLuminousEfficacyMax_lm_W * kPbrtCieYIntegral_nm)}};
    for (const auto& st : statements) {
        blockRules(st);
        statement(st);
    }
    // pbrt-v4 refuses these at the end of its input too (EndOfFiles).
    if (current_object_)
        fail(object_loc_,
             "ObjectBegin \"" + current_object_name_ + "\" is never closed by ObjectEnd");
    for (size_t i = 0; i < stack_kind_.size(); ++i)
        fail(stack_loc_[i],
             std::string(stack_kind_[i] == 'A' ? "AttributeBegin" : "TransformBegin") +
                 " is never closed by " +
                 (stack_kind_[i] == 'A' ? "AttributeEnd" : "TransformEnd"));
    if (!world_) {
        if (statements.empty())
            throw InputError(out_.source + ":1: no pbrt-v4 statement (an empty scene file)");
        fail(statements.back().loc, "the file ends without WorldBegin: it describes no scene");
    }
    finishCamera();
    if (s["lights"].empty()) s.erase("lights");
    return std::move(out_);
}

// pbrt-v4's two blocks (its VERIFY_OPTIONS and VERIFY_WORLD): rendering options before
// WorldBegin, the scene after it (Attribute, ColorSpace, Option and media go anywhere). A Camera
// after WorldBegin was taken as at the origin, a Shape before it was placed through the camera's
// matrix, both in silence.
void Converter::blockRules(const PbrtStatement& st) {
    static const std::set<std::string> options_only = {"Camera",     "Film",          "Sampler",
                                                       "Integrator", "PixelFilter",   "Accelerator",
                                                       "WorldBegin", "TransformTimes"};
    static const std::set<std::string> world_only = {
        "AttributeBegin",    "AttributeEnd",    "Shape",
        "LightSource",       "AreaLightSource", "Material",
        "MakeNamedMaterial", "NamedMaterial",   "Texture",
        "ObjectBegin",       "ObjectEnd",       "ObjectInstance",
        "ReverseOrientation"};
    const std::string& k = st.keyword;
    if (world_ && options_only.count(k))
        fail(st.loc, k == "WorldBegin" ? std::string("a second WorldBegin")
                                       : k + " after WorldBegin (pbrt-v4 takes rendering options "
                                             "only before it)");
    if (!world_ && world_only.count(k))
        fail(st.loc, k + " before WorldBegin (pbrt-v4 takes the scene only after it)");
}

void Converter::statement(const PbrtStatement& st) {
    const std::string& k = st.keyword;
    const auto& n = st.numbers;
    if (k == "AttributeBegin" || k == "TransformBegin") {
        stack_.push_back(gs_);
        stack_kind_.push_back(k == "AttributeBegin" ? 'A' : 'T');
        stack_loc_.push_back(st.loc);
    } else if (k == "AttributeEnd" || k == "TransformEnd") {
        if (stack_.empty()) fail(st.loc, "unmatched " + k);
        if (k == "AttributeEnd") {
            gs_ = stack_.back();
        } else {
            gs_.ctm = stack_.back().ctm;
        }
        stack_.pop_back();
        stack_kind_.pop_back();
        stack_loc_.pop_back();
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
            fail(st.loc, "CoordSysTransform: no coordinate system named \"" + st.strings[0] + "\"");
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
            unsupported("ColorSpace", st.loc, "ColorSpace \"" + st.strings[0] + "\" (only srgb)");
    } else if (k == "Option") {
        unsupported("Option", st.loc, "Option");
    } else if (k == "MakeNamedMedium" || k == "MediumInterface") {
        if (k == "MediumInterface" && std::all_of(st.strings.begin(), st.strings.end(),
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
        if (target != "shape" && target != "light" && target != "material" && target != "medium" &&
            target != "texture")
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
        stack_loc_.push_back(st.loc);
        object_loc_ = st.loc;
        current_object_ = &objects_[st.strings[0]];
        current_object_name_ = st.strings[0];
    } else if (k == "ObjectEnd") {
        if (!current_object_) fail(st.loc, "ObjectEnd without ObjectBegin");
        current_object_ = nullptr;
        if (!stack_.empty()) {
            gs_ = stack_.back();
            stack_.pop_back();
            stack_kind_.pop_back();
            stack_loc_.pop_back();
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

void Converter::camera(const PbrtStatement& st) {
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

void Converter::finishCamera() {
    if (!camera_) return;
    const PbrtStatement& st = *camera_;
    Params p(*this, st, nullptr, "Camera \"perspective\"");
    const double fov = p.getFloat("fov", 90);
    // A frame aspect other than the film's stretches pbrt-v4's pixels; Candela's are square.
    const double aspect = film_width_ / film_height_;
    const double frame_aspect = p.getFloat("frameaspectratio", aspect);
    // (To 1e-4: exporters round 16:9 to 1.77778.)
    if (std::abs(frame_aspect - aspect) > 1e-4 * aspect) {
        char text[160];
        std::snprintf(text, sizeof text,
                      "Camera frameaspectratio %g other than the film's %g (non-square pixels)",
                      frame_aspect, aspect);
        unsupported("frameaspectratio", st.loc, text, "the film's used");
    }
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
    const double half = fov * kPi / 360.0;
    const double fov_h = aspect > 1 ? 2.0 * std::atan(aspect * std::tan(half)) * 180.0 / kPi : fov;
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

void Converter::film(const PbrtStatement& st) {
    const std::string& type = st.strings[0];
    Params p(*this, st, nullptr, "Film \"" + type + "\"");
    if (type != "rgb" && type != "gbuffer" && type != "spectral") {
        unsupported("Film", st.loc, "Film \"" + type + "\"");
        return;
    }
    film_loc_ = st.loc;
    film_width_ = p.getInt("xresolution", 1280);
    film_height_ = p.getInt("yresolution", 720);
    if (!(film_width_ >= 1 && film_height_ >= 1 && film_width_ <= 65536 && film_height_ <= 65536))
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

void Converter::sampler(const PbrtStatement& st) {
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

void Converter::integrator(const PbrtStatement& st) {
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

void Params::finish() {
    for (const auto& p : st_.params)
        if (!used_.count(p.name))
            c_.unsupported(what_ + " " + p.name, p.loc, what_ + ": parameter \"" + p.name + "\"");
}

}  // namespace candela::pbrt_import

namespace candela {

using pbrt_import::Converter;
namespace fs = std::filesystem;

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
