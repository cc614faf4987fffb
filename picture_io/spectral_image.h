// An in-memory spectral image: what a spectral OpenEXR (Fichet, Pacanowski and Wilkie, "An
// OpenEXR Layout for Spectral Images", JCGT 10(3), 2021) holds, independent of the file format.
//
//  - width x height pixels, row by row from the top, x fastest;
//  - N spectral bins, each a centre and a width in nm (strictly increasing centres);
//  - emissive (values are spectral radiance in W/m2/sr/nm, the mean over the bin) or reflective
//    (values are dimensionless reflectance factors in [0, 1] nominally);
//  - optional extra float planes (radiance, luminance, X, Y, Z, R, G, B, ...), each with a unit;
//  - header string attributes (spp, seed, wavelength range, ...), written as they are.
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace candela {

enum class SpectralKind { Emissive, Reflective };

// Spectral bins in nm. Bin i covers [centre_nm[i] - width_nm[i]/2, centre_nm[i] + width_nm[i]/2].
struct SpectralBins {
    std::vector<double> centre_nm;
    std::vector<double> width_nm;

    std::size_t size() const { return centre_nm.size(); }
    double lowerEdge_nm(std::size_t i) const { return centre_nm[i] - 0.5 * width_nm[i]; }
    double upperEdge_nm(std::size_t i) const { return centre_nm[i] + 0.5 * width_nm[i]; }

    // Bins from centres alone (a file stores only centres): each bin reaches halfway to its
    // neighbours, the end bins are symmetric about their centre, and a lone bin is 1 nm wide.
    // Centres must be positive and strictly increasing (InputError naming `what` otherwise).
    static SpectralBins fromCentres(std::vector<double> centre_nm, const std::string& what);
    // Contiguous bins of equal width bin_nm covering [min_nm, max_nm] (the last may be narrower).
    static SpectralBins uniform(double min_nm, double max_nm, double bin_nm);
};

// One non-spectral channel: values per pixel, with its unit ("cd.m^-2"; empty if unknown).
struct ImagePlane {
    std::string name;
    std::string unit;
    std::vector<float> values;
};

class SpectralImage {
  public:
    SpectralImage() = default;
    SpectralImage(int width, int height, SpectralBins bins, SpectralKind kind);
    // Adopts `spectral` (pixel-major, bins per pixel; InputError unless it has that size).
    SpectralImage(int width, int height, SpectralBins bins, SpectralKind kind,
                  std::vector<float>&& spectral);

    int width() const { return width_; }
    int height() const { return height_; }
    std::size_t pixelCount() const { return static_cast<std::size_t>(width_) * height_; }
    const SpectralBins& bins() const { return bins_; }
    std::size_t binCount() const { return bins_.size(); }
    SpectralKind kind() const { return kind_; }

    // The N values of pixel p (p = y * width + x), contiguous.
    float* pixel(std::size_t p) { return spectral_.data() + p * bins_.size(); }
    const float* pixel(std::size_t p) const { return spectral_.data() + p * bins_.size(); }
    float& value(int x, int y, std::size_t bin) { return pixel(index(x, y))[bin]; }
    float value(int x, int y, std::size_t bin) const { return pixel(index(x, y))[bin]; }
    std::vector<float>& spectralData() { return spectral_; }
    const std::vector<float>& spectralData() const { return spectral_; }

    // Extra planes in insertion order. addPlane replaces a plane of the same name.
    ImagePlane& addPlane(const std::string& name, const std::string& unit);
    const ImagePlane* findPlane(const std::string& name) const;
    ImagePlane* findPlane(const std::string& name);
    const std::vector<ImagePlane>& planes() const { return planes_; }

    // Header string attributes (name -> value), written to the file as they are.
    std::map<std::string, std::string>& attributes() { return attributes_; }
    const std::map<std::string, std::string>& attributes() const { return attributes_; }

    // When true, R, G, B planes are scene-linear Rec.709 (D65) and the writer adds the EXR
    // `chromaticities` attribute for them; the reader sets it when the file has that attribute.
    bool rec709Chromaticities = false;

  private:
    std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * width_ + x; }

    int width_ = 0, height_ = 0;
    SpectralBins bins_;
    SpectralKind kind_ = SpectralKind::Emissive;
    std::vector<float> spectral_;
    std::vector<ImagePlane> planes_;
    std::map<std::string, std::string> attributes_;
};

}  // namespace candela
