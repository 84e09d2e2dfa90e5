// Zoom videos: the keyframes' interpolation, and a video from glint
// mandelbrot decoded through FFmpeg's libraries: its frame count, size,
// codec and one frame's content against the interpolated keyframes.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>
#include <variant>
#include <vector>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libswscale/swscale.h>
}

#include <glint/core/png.h>
#include <glint/escape/coloring.h>
#include <glint/escape/location.h>
#include <glint/media/video.h>

#include "support/cli_runner.h"
#include "support/image_compare.h"

namespace glint::test {
namespace {

TEST(MediaVideo, FrameDepthRunsFromTheFirstKeyframeToTheLast) {
  EXPECT_EQ(media::frame_depth(0, 15, 4), 0.0);
  EXPECT_EQ(media::frame_depth(7, 15, 4), 1.5);
  EXPECT_EQ(media::frame_depth(14, 15, 4), 3.0);
}

TEST(MediaVideo, KeyframesHalveTheZoom) {
  EXPECT_NEAR(std::stod(media::keyframe_zoom(3.0, 0, 4, false)), 1000.0, 1e-9);
  EXPECT_NEAR(std::stod(media::keyframe_zoom(3.0, 1, 4, false)), 500.0, 1e-9);
  EXPECT_NEAR(std::stod(media::keyframe_zoom(3.0, 3, 4, false)), 125.0, 1e-9);
  EXPECT_NEAR(std::stod(media::keyframe_zoom(3.0, 0, 4, true)), 125.0, 1e-9);
  // Deep: the exponent apart, the mantissa to 13 digits.
  const std::string deep = media::keyframe_zoom(1000.0, 1, 2, false);
  EXPECT_NEAR(std::stod(deep.substr(0, deep.find('e'))), 5.0, 1e-12);
  EXPECT_EQ(deep.substr(deep.find('e')), "e999");
}

Image8 flat(int width, int height, std::uint8_t value) {
  Image8 image(width, height, 3);
  std::fill(image.samples.begin(), image.samples.end(), value);
  return image;
}

TEST(MediaVideo, InnerKeyframeCoversTheMiddle) {
  const Image8 outer = flat(16, 8, 200), inner = flat(16, 8, 10);
  // At the outer keyframe's zoom the inner one covers the middle half.
  const Image8 start = media::interpolate_keyframes(outer, inner, 0.0);
  EXPECT_EQ(start.pixel(0, 0)[0], 200);
  EXPECT_EQ(start.pixel(3, 3)[0], 200);
  EXPECT_EQ(start.pixel(4, 2)[0], 10);
  EXPECT_EQ(start.pixel(11, 5)[0], 10);
  EXPECT_EQ(start.pixel(12, 5)[0], 200);
  // Twice the zoom: the inner keyframe, exactly.
  Image8 detailed = flat(16, 8, 0);
  for (std::size_t k = 0; k < detailed.samples.size(); ++k) detailed.samples[k] = static_cast<std::uint8_t>(k % 251);
  EXPECT_EQ(media::interpolate_keyframes(outer, detailed, 1.0).samples, detailed.samples);
  // The outer keyframe's own pixels at its zoom, outside the middle.
  Image8 ring = flat(16, 8, 0);
  for (std::size_t k = 0; k < ring.samples.size(); ++k) ring.samples[k] = static_cast<std::uint8_t>(k % 199);
  const Image8 at_outer = media::interpolate_keyframes(ring, inner, 0.0);
  EXPECT_EQ(at_outer.pixel(1, 6)[2], ring.pixel(1, 6)[2]);
  EXPECT_EQ(at_outer.pixel(14, 0)[1], ring.pixel(14, 0)[1]);
}

// Every frame of a video, decoded and converted to 8-bit RGB by FFmpeg.
struct Decoded {
  std::string codec;
  int width = 0, height = 0;
  AVPixelFormat format = AV_PIX_FMT_NONE;
  AVRational rate{0, 1};
  std::vector<Image8> frames;
};

Decoded decode_video(const std::string& path) {
  Decoded out;
  AVFormatContext* format = nullptr;
  if (avformat_open_input(&format, path.c_str(), nullptr, nullptr) < 0) return out;
  avformat_find_stream_info(format, nullptr);
  const int index = av_find_best_stream(format, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  AVStream* stream = format->streams[index];
  const AVCodec* codec = avcodec_find_decoder(stream->codecpar->codec_id);
  AVCodecContext* context = avcodec_alloc_context3(codec);
  avcodec_parameters_to_context(context, stream->codecpar);
  avcodec_open2(context, codec, nullptr);
  out.codec = codec->name;
  out.width = context->width;
  out.height = context->height;
  out.format = context->pix_fmt;
  out.rate = stream->avg_frame_rate;
  AVPacket* packet = av_packet_alloc();
  AVFrame* frame = av_frame_alloc();
  SwsContext* scale = nullptr;
  auto drain = [&] {
    while (avcodec_receive_frame(context, frame) == 0) {
      scale =
          sws_getCachedContext(scale, frame->width, frame->height, static_cast<AVPixelFormat>(frame->format),
                               frame->width, frame->height, AV_PIX_FMT_RGB24, SWS_BILINEAR, nullptr, nullptr, nullptr);
      Image8 image(frame->width, frame->height, 3);
      std::uint8_t* planes[1] = {image.samples.data()};
      const int strides[1] = {3 * frame->width};
      sws_scale(scale, frame->data, frame->linesize, 0, frame->height, planes, strides);
      out.frames.push_back(std::move(image));
    }
  };
  while (av_read_frame(format, packet) >= 0) {
    if (packet->stream_index == index) avcodec_send_packet(context, packet);
    av_packet_unref(packet);
    drain();
  }
  avcodec_send_packet(context, nullptr);
  drain();
  sws_freeContext(scale);
  av_frame_free(&frame);
  av_packet_free(&packet);
  avcodec_free_context(&context);
  avformat_close_input(&format);
  return out;
}

// The means of 2 x 2 blocks.
Image8 halved(const Image8& image) {
  Image8 out(image.width / 2, image.height / 2, 3);
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x)
      for (int c = 0; c < 3; ++c)
        out.pixel(x, y)[c] =
            static_cast<std::uint8_t>((image.pixel(2 * x, 2 * y)[c] + image.pixel(2 * x + 1, 2 * y)[c] +
                                       image.pixel(2 * x, 2 * y + 1)[c] + image.pixel(2 * x + 1, 2 * y + 1)[c] + 2) /
                                      4);
  return out;
}

Image8 read_rgb8(const std::string& path) {
  auto read = read_png(path);
  EXPECT_TRUE(read) << read.error().message();
  return std::get<Image8>(*read);
}

TEST(MediaVideo, MandelbrotZoomVideoDecodes) {
  const std::string dir = fresh_folder("video");
  const std::string video = dir + "/zoom.mp4";
  const CliRun run = run_glint({"mandelbrot",
                                "--re",
                                "-0.743643887037151",
                                "--im",
                                "0.131825904205330",
                                "--zoom",
                                "2000",
                                "--size",
                                "128x96",
                                "--iterations",
                                "400",
                                "--smooth",
                                "--frames",
                                "4",
                                "--video",
                                video,
                                "--fps",
                                "10",
                                "--length",
                                "1.5",
                                "--write-location",
                                dir + "/k.txt",
                                "-o",
                                dir + "/k.png",
                                "-q"},
                               300);
  ASSERT_EQ(run.exit_status, 0) << run.err;
  // Keyframe k has half the zoom of keyframe k - 1.
  for (int k = 0; k < 4; ++k) {
    auto location = escape::read_location(escape::frame_path(dir + "/k.txt", k, 4));
    ASSERT_TRUE(location);
    EXPECT_NEAR(std::stod(location->view.zoom), 2000.0 / std::exp2(k), 1e-9);
  }
  const Decoded decoded = decode_video(video);
  // Debian 12's FFmpeg has libx264; another build may fall back to MPEG-4.
  EXPECT_EQ(decoded.codec, media::video_encoder_name() == "mpeg4" ? "mpeg4" : "h264");
  EXPECT_EQ(decoded.width, 128);
  EXPECT_EQ(decoded.height, 96);
  EXPECT_EQ(decoded.format, AV_PIX_FMT_YUV420P);
  EXPECT_EQ(decoded.rate.num, 10);
  EXPECT_EQ(decoded.rate.den, 1);
  ASSERT_EQ(decoded.frames.size(), 15u);  // 10 frames a second for 1.5 seconds

  // From the outermost keyframe (k-0003) in to the view (k-0000): frame 7
  // is at depth 1.5, between k-0002 and k-0001. yuv420p keeps colour at
  // half resolution, so the frames are compared as 2 x 2 block means: what
  // is left is H.264's loss at quality 18 on this detailed small picture,
  // a mean of about 3 levels (2.95 and 3.08 measured for frames 7 and 14;
  // the first frame, a wrong match, is 39 off).
  const Image8 expected =
      media::interpolate_keyframes(read_rgb8(dir + "/k-0002.png"), read_rgb8(dir + "/k-0001.png"), 0.5);
  Tolerance tolerance;
  tolerance.max_mean_difference = 6.0;
  tolerance.pixel_threshold = 32;
  tolerance.max_share_over_threshold = 0.05;
  const Comparison middle = compare_images(halved(decoded.frames[7]), halved(expected), tolerance, "video-frame-7");
  EXPECT_TRUE(middle.passed) << middle.report;
  const Image8 view = halved(read_rgb8(dir + "/k-0000.png"));
  const Comparison last = compare_images(halved(decoded.frames[14]), view, tolerance, "video-last");
  EXPECT_TRUE(last.passed) << last.report;
  // Not any frame would do: the first frame is far from the view.
  const Comparison first = compare_images(halved(decoded.frames[0]), view, tolerance, "video-first");
  EXPECT_FALSE(first.passed) << first.report;
}

TEST(MediaVideo, RefusesWhatCannotMakeAVideo) {
  const std::string dir = fresh_folder("video-bad");
  CliRun run = run_glint({"mandelbrot", "--size", "32x32", "--video", dir + "/v.mp4", "-o", dir + "/a.png", "-q"});
  EXPECT_EQ(run.exit_status, 2);
  EXPECT_NE(run.err.find("--video: needs --frames 2 or more"), std::string::npos) << run.err;
  run = run_glint(
      {"mandelbrot", "--size", "33x32", "--frames", "2", "--video", dir + "/v.mp4", "-o", dir + "/a.png", "-q"});
  EXPECT_EQ(run.exit_status, 2);  // before any frame is rendered
  EXPECT_NE(run.err.find("even width and height"), std::string::npos) << run.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/a-0000.png"));
  run = run_glint(
      {"mandelbrot", "--size", "32x32", "--frames", "2", "--video", dir + "/none/v.mp4", "-o", dir + "/a.png", "-q"});
  EXPECT_EQ(run.exit_status, 1);
  EXPECT_NE(run.err.find("none/v.mp4"), std::string::npos) << run.err;
}

}  // namespace
}  // namespace glint::test
