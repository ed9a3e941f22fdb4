#pragma once
/// \file preprocess.h
/// \brief Image preparation before filtering: anti-aliased downsampling, contrast normalisation,
/// crops (the seed's left/right halves, tiles).

#include <pcl_terrain/texton/gray_image.h>

#include <vector>

namespace pcl_terrain::texton {

/// \brief Gaussian blur with standard deviation sigma [px], separable, mirrored borders.
/// sigma <= 0 returns the input unchanged.
GrayImage gaussianBlur(const GrayImage& image, double sigma);

/// \brief Shrinks by factor (>= 1; 4 is the seed's 1/4) after a Gaussian anti-alias blur of
/// sigma = (factor - 1) / 2 [px] (scikit-image's choice), bilinear resampling at pixel centres.
/// The output is max(1, round(side / factor)) per side. factor == 1 returns a copy.
/// \throws std::invalid_argument for factor < 1.
GrayImage downsample(const GrayImage& image, double factor);

/// \brief Zero mean, unit variance (VZ's per-image normalisation): removes global brightness and
/// contrast so that textons describe structure, not exposure. A constant image becomes all zeros.
GrayImage normaliseContrast(const GrayImage& image);

/// \brief The rectangle [x0, x0 + w) x [y0, y0 + h) [px], clipped to the image.
GrayImage crop(const GrayImage& image, int x0, int y0, int w, int h);

/// \brief The rectangle [x0, x0 + w) x [y0, y0 + h) [px] of a response image, clipped.
ResponseImage cropResponses(const ResponseImage& responses, int x0, int y0, int w, int h);

/// \brief Non-overlapping tiles of tile x tile [px], row by row; the remainder at the right and
/// bottom edges is dropped. Returns no tile when the image is smaller than one tile.
std::vector<GrayImage> tiles(const GrayImage& image, int tile);

}  // namespace pcl_terrain::texton
