#include "support/exr_test_writer.h"

#include <ImfChannelList.h>
#include <ImfChromaticitiesAttribute.h>
#include <ImfFloatVectorAttribute.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfMultiPartOutputFile.h>
#include <ImfOutputFile.h>
#include <ImfOutputPart.h>
#include <ImfPartType.h>
#include <ImfStringAttribute.h>
#include <ImfTiledOutputFile.h>
#include <ImfTiledOutputPart.h>
#include <half.h>

#include <memory>

#include "spectral/error.h"

namespace candela {
namespace {

// Pixel buffers for one part, kept alive until the part is written.
struct PartBuffers {
    std::vector<std::vector<float>> floats;
    std::vector<std::vector<half>> halves;
    Imf::FrameBuffer fb;
};

Imath::Box2i dataWindowOf(const ExrTestPart& p) {
    return Imath::Box2i(Imath::V2i(p.x0, p.y0),
                        Imath::V2i(p.x0 + p.width - 1, p.y0 + p.height - 1));
}

// Parts of one file must share the display window: the union of the data windows.
Imf::Header headerOf(const ExrTestPart& p, int index, bool multipart,
                     const Imath::Box2i& display_window) {
    Imf::Header h(display_window, dataWindowOf(p));
    h.compression() = Imf::ZIP_COMPRESSION;
    for (const auto& [k, v] : p.attributes) h.insert(k, Imf::StringAttribute(v));
    for (const auto& [k, v] : p.float_attributes) {
        if (k == "chromaticities" && v.size() == 8)
            h.insert(k, Imf::ChromaticitiesAttribute(Imf::Chromaticities(
                            {v[0], v[1]}, {v[2], v[3]}, {v[4], v[5]}, {v[6], v[7]})));
        else
            h.insert(k, Imf::FloatVectorAttribute(v));
    }
    for (const auto& c : p.channels)
        h.channels().insert(c.name, Imf::Channel(c.half ? Imf::HALF : Imf::FLOAT));
    if (p.tiled) h.setTileDescription(Imf::TileDescription(p.tile, p.tile, Imf::ONE_LEVEL));
    if (multipart) {
        h.setName(p.name.empty() ? "part" + std::to_string(index) : p.name);
        h.setType(p.tiled ? Imf::TILEDIMAGE : Imf::SCANLINEIMAGE);
    }
    return h;
}

std::unique_ptr<PartBuffers> buffersOf(const ExrTestPart& p) {
    auto b = std::make_unique<PartBuffers>();
    const std::size_t count = static_cast<std::size_t>(p.width) * p.height;
    const std::ptrdiff_t origin = static_cast<std::ptrdiff_t>(p.y0) * p.width + p.x0;
    b->floats.reserve(p.channels.size());
    b->halves.reserve(p.channels.size());
    for (const auto& c : p.channels) {
        if (c.values.size() != count)
            throw IoError("writeTestExr: channel " + c.name + " has the wrong number of values");
        if (c.half) {
            b->halves.emplace_back(c.values.begin(), c.values.end());
            b->fb.insert(
                c.name,
                Imf::Slice(Imf::HALF, reinterpret_cast<char*>(b->halves.back().data() - origin),
                           sizeof(half), p.width * sizeof(half)));
        } else {
            b->floats.push_back(c.values);
            b->fb.insert(
                c.name,
                Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(b->floats.back().data() - origin),
                           sizeof(float), p.width * sizeof(float)));
        }
    }
    return b;
}

}  // namespace

void writeTestExr(const std::string& path, const std::vector<ExrTestPart>& parts) {
    if (parts.empty()) throw IoError("writeTestExr: no parts");
    try {
        if (parts.size() == 1) {
            const ExrTestPart& p = parts[0];
            const auto b = buffersOf(p);
            if (p.tiled) {
                Imf::TiledOutputFile out(path.c_str(), headerOf(p, 0, false, dataWindowOf(p)));
                out.setFrameBuffer(b->fb);
                out.writeTiles(0, out.numXTiles() - 1, 0, out.numYTiles() - 1);
            } else {
                Imf::OutputFile out(path.c_str(), headerOf(p, 0, false, dataWindowOf(p)));
                out.setFrameBuffer(b->fb);
                out.writePixels(p.height);
            }
            return;
        }
        Imath::Box2i display;
        for (const auto& p : parts) display.extendBy(dataWindowOf(p));
        std::vector<Imf::Header> headers;
        for (std::size_t i = 0; i < parts.size(); ++i)
            headers.push_back(headerOf(parts[i], static_cast<int>(i), true, display));
        Imf::MultiPartOutputFile out(path.c_str(), headers.data(),
                                     static_cast<int>(headers.size()));
        for (std::size_t i = 0; i < parts.size(); ++i) {
            const auto b = buffersOf(parts[i]);
            if (parts[i].tiled) {
                Imf::TiledOutputPart part(out, static_cast<int>(i));
                part.setFrameBuffer(b->fb);
                part.writeTiles(0, part.numXTiles() - 1, 0, part.numYTiles() - 1);
            } else {
                Imf::OutputPart part(out, static_cast<int>(i));
                part.setFrameBuffer(b->fb);
                part.writePixels(parts[i].height);
            }
        }
    } catch (const IoError&) {
        throw;
    } catch (const std::exception& e) {
        throw IoError(path + ": writeTestExr: " + e.what());
    }
}

}  // namespace candela
