#include <glint/media/video.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <variant>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/log.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <glint/core/file.h>
#include <glint/core/png.h>

namespace glint::media {
namespace {

std::string av_error_text(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, text, sizeof text);
  return text;
}

const AVCodec* find_encoder() {
  if (const AVCodec* x264 = avcodec_find_encoder_by_name("libx264")) return x264;
  if (const AVCodec* h264 = avcodec_find_encoder(AV_CODEC_ID_H264)) return h264;
  return avcodec_find_encoder(AV_CODEC_ID_MPEG4);
}

// A keyframe PNG as 8-bit RGB.
Result<Image8> read_keyframe(const std::string& path) {
  auto read = read_png(path);
  if (!read) return read.error();
  Image8 image;
  if (auto* eight = std::get_if<Image8>(&*read)) {
    image = std::move(*eight);
  } else {
    const Image16& sixteen = std::get<Image16>(*read);
    image = Image8(sixteen.width, sixteen.height, sixteen.channels);
    for (std::size_t k = 0; k < sixteen.samples.size(); ++k)
      image.samples[k] = static_cast<std::uint8_t>((sixteen.samples[k] * 255u + 32767u) / 65535u);
  }
  if (image.channels != 3) return make_error("expected an RGB keyframe", path);
  return image;
}

void sample_bilinear(const Image8& image, double u, double v, std::uint8_t* out) {
  const double sx = std::clamp(u - 0.5, 0.0, image.width - 1.0);
  const double sy = std::clamp(v - 0.5, 0.0, image.height - 1.0);
  const int x0 = static_cast<int>(sx), y0 = static_cast<int>(sy);
  const int x1 = std::min(x0 + 1, image.width - 1), y1 = std::min(y0 + 1, image.height - 1);
  const double fx = sx - x0, fy = sy - y0;
  for (int c = 0; c < 3; ++c) {
    const double top = image.pixel(x0, y0)[c] * (1 - fx) + image.pixel(x1, y0)[c] * fx;
    const double bottom = image.pixel(x0, y1)[c] * (1 - fx) + image.pixel(x1, y1)[c] * fx;
    out[c] = static_cast<std::uint8_t>(top * (1 - fy) + bottom * fy + 0.5);
  }
}

// The muxer writes through the FILE* that write_file_atomically opens.
int write_to_file(void* opaque, std::uint8_t* data, int size) {
  auto* file = static_cast<std::FILE*>(opaque);
  return std::fwrite(data, 1, static_cast<std::size_t>(size), file) == static_cast<std::size_t>(size) ? size
                                                                                                      : AVERROR(EIO);
}

std::int64_t seek_file(void* opaque, std::int64_t offset, int whence) {
  auto* file = static_cast<std::FILE*>(opaque);
  if (whence == AVSEEK_SIZE) return -1;
  if (std::fseek(file, static_cast<long>(offset), whence & ~AVSEEK_FORCE) != 0) return AVERROR(errno);
  return std::ftell(file);
}

// Everything FFmpeg allocates for one video, freed whatever way it ends.
struct Encoder {
  AVFormatContext* format = nullptr;
  AVIOContext* io = nullptr;
  AVCodecContext* codec = nullptr;
  AVStream* stream = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  SwsContext* scale = nullptr;

  Encoder() = default;
  Encoder(const Encoder&) = delete;
  Encoder& operator=(const Encoder&) = delete;
  ~Encoder() {
    sws_freeContext(scale);
    av_packet_free(&packet);
    av_frame_free(&frame);
    avcodec_free_context(&codec);
    if (io != nullptr) av_freep(&io->buffer);
    avio_context_free(&io);
    avformat_free_context(format);
  }

  // Sends `input` (nullptr: the end) and muxes the packets it gives back.
  Status send(const AVFrame* input, const std::string& path) {
    if (int e = avcodec_send_frame(codec, input); e < 0) return make_error("encoding: " + av_error_text(e), path);
    for (;;) {
      const int e = avcodec_receive_packet(codec, packet);
      if (e == AVERROR(EAGAIN) || e == AVERROR_EOF) return {};
      if (e < 0) return make_error("encoding: " + av_error_text(e), path);
      // libx264 leaves the duration 0; the MP4 muxer's edit list would then end at the
      // last frame's start, and players drop that frame.
      if (packet->duration == 0) packet->duration = 1;
      av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
      packet->stream_index = stream->index;
      if (int w = av_interleaved_write_frame(format, packet); w < 0)
        return make_error("writing: " + av_error_text(w), path);
    }
  }
};

Status encode(std::FILE* out, const std::string& path, const std::vector<std::string>& keyframes,
              const VideoSettings& settings, const std::function<void(std::size_t, std::size_t)>& progress) {
  av_log_set_level(AV_LOG_QUIET);  // the library never prints (FFmpeg's log is process-wide)
  const std::size_t frames =
      std::max<std::size_t>(2, static_cast<std::size_t>(std::llround(settings.fps * settings.seconds)));
  Image8 outer, inner;
  std::size_t loaded = 0;  // keyframes outer, inner = loaded - 2, loaded - 1
  auto load_through = [&](std::size_t last) -> Status {
    while (loaded <= last) {
      auto image = read_keyframe(keyframes[loaded]);
      if (!image) return image.error();
      if (loaded > 0 && (image->width != inner.width || image->height != inner.height))
        return make_error("keyframes differ in size: " + std::to_string(image->width) + "x" +
                              std::to_string(image->height) + ", the first " + std::to_string(inner.width) + "x" +
                              std::to_string(inner.height),
                          keyframes[loaded]);
      outer = std::move(inner);
      inner = std::move(*image);
      ++loaded;
    }
    return {};
  };
  GLINT_TRY(load_through(1));
  const int width = inner.width, height = inner.height;
  if (width % 2 != 0 || height % 2 != 0)
    return make_error(
        "a video (yuv420p) needs an even width and height, not " + std::to_string(width) + "x" + std::to_string(height),
        keyframes[0]);

  Encoder enc;
  const AVCodec* codec = find_encoder();
  if (codec == nullptr) return make_error("this FFmpeg build has no H.264 or MPEG-4 encoder", path);
  if (avformat_alloc_output_context2(&enc.format, nullptr, nullptr, path.c_str()) < 0 || enc.format == nullptr)
    if (avformat_alloc_output_context2(&enc.format, nullptr, "mp4", nullptr) < 0 || enc.format == nullptr)
      return make_error("no container for this name", path);
  const bool seekable = std::ftell(out) >= 0;
  constexpr int buffer_size = 1 << 16;
  auto* buffer = static_cast<unsigned char*>(av_malloc(buffer_size));
  enc.io = avio_alloc_context(buffer, buffer_size, 1, out, nullptr, write_to_file, seekable ? seek_file : nullptr);
  if (enc.io == nullptr) {
    av_free(buffer);
    return make_error("out of memory", path);
  }
  enc.format->pb = enc.io;
  enc.format->flags |= AVFMT_FLAG_CUSTOM_IO;

  enc.codec = avcodec_alloc_context3(codec);
  enc.stream = avformat_new_stream(enc.format, nullptr);
  enc.frame = av_frame_alloc();
  enc.packet = av_packet_alloc();
  if (enc.codec == nullptr || enc.stream == nullptr || enc.frame == nullptr || enc.packet == nullptr)
    return make_error("out of memory", path);
  enc.codec->width = width;
  enc.codec->height = height;
  enc.codec->pix_fmt = AV_PIX_FMT_YUV420P;
  enc.codec->time_base = AVRational{1, settings.fps};
  enc.codec->framerate = AVRational{settings.fps, 1};
  enc.codec->color_range = AVCOL_RANGE_MPEG;  // what swscale's RGB -> yuv420p writes: BT.601, limited range
  enc.codec->colorspace = AVCOL_SPC_SMPTE170M;
  enc.codec->thread_count = static_cast<int>(settings.threads);
  if (enc.format->oformat->flags & AVFMT_GLOBALHEADER) enc.codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  AVDictionary* options = nullptr;
  if (codec->id == AV_CODEC_ID_H264) {
    av_dict_set(&options, "crf", std::to_string(settings.quality).c_str(), 0);
    av_dict_set(&options, "preset", "medium", 0);
  } else {
    enc.codec->flags |= AV_CODEC_FLAG_QSCALE;
    enc.codec->global_quality = FF_QP2LAMBDA * 3;
  }
  const int opened = avcodec_open2(enc.codec, codec, &options);
  av_dict_free(&options);
  if (opened < 0) return make_error(std::string("cannot open ") + codec->name + ": " + av_error_text(opened), path);
  if (avcodec_parameters_from_context(enc.stream->codecpar, enc.codec) < 0)
    return make_error("cannot set the stream's parameters", path);
  enc.stream->time_base = enc.codec->time_base;
  enc.stream->avg_frame_rate = enc.codec->framerate;
  AVDictionary* mux = nullptr;
  if (!seekable) av_dict_set(&mux, "movflags", "frag_keyframe+empty_moov", 0);  // a stream cannot seek back
  const int header = avformat_write_header(enc.format, &mux);
  av_dict_free(&mux);
  if (header < 0) return make_error("cannot start the video: " + av_error_text(header), path);

  enc.frame->format = AV_PIX_FMT_YUV420P;
  enc.frame->width = width;
  enc.frame->height = height;
  if (av_frame_get_buffer(enc.frame, 0) < 0) return make_error("out of memory", path);
  enc.scale = sws_getContext(width, height, AV_PIX_FMT_RGB24, width, height, AV_PIX_FMT_YUV420P, SWS_BILINEAR, nullptr,
                             nullptr, nullptr);
  if (enc.scale == nullptr) return make_error("cannot convert RGB to yuv420p", path);

  for (std::size_t index = 0; index < frames; ++index) {
    const double depth = frame_depth(index, frames, keyframes.size());
    const std::size_t outer_index = std::min(static_cast<std::size_t>(depth), keyframes.size() - 2);
    GLINT_TRY(load_through(outer_index + 1));
    const Image8 picture = interpolate_keyframes(outer, inner, depth - static_cast<double>(outer_index));
    if (av_frame_make_writable(enc.frame) < 0) return make_error("out of memory", path);
    const std::uint8_t* source[1] = {picture.samples.data()};
    const int stride[1] = {3 * width};
    sws_scale(enc.scale, source, stride, 0, height, enc.frame->data, enc.frame->linesize);
    enc.frame->pts = static_cast<std::int64_t>(index);
    GLINT_TRY(enc.send(enc.frame, path));
    if (progress) progress(index + 1, frames);
  }
  GLINT_TRY(enc.send(nullptr, path));
  if (int e = av_write_trailer(enc.format); e < 0)
    return make_error("cannot finish the video: " + av_error_text(e), path);
  avio_flush(enc.io);
  if (enc.io->error < 0) return make_error("writing: " + av_error_text(enc.io->error), path);
  return {};
}

}  // namespace

double frame_depth(std::size_t index, std::size_t frames, std::size_t keyframes) {
  if (frames < 2 || keyframes < 2) return 0;
  return static_cast<double>(keyframes - 1) * static_cast<double>(index) / static_cast<double>(frames - 1);
}

Image8 interpolate_keyframes(const Image8& outer, const Image8& inner, double fraction) {
  const int width = outer.width, height = outer.height;
  Image8 out(width, height, 3);
  const double outer_scale = std::exp2(-fraction), inner_scale = std::exp2(1.0 - fraction);
  const double cx = width / 2.0, cy = height / 2.0;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const double px = x + 0.5 - cx, py = y + 0.5 - cy;
      const double ix = px * inner_scale + cx, iy = py * inner_scale + cy;
      if (ix >= 0.5 && ix <= width - 0.5 && iy >= 0.5 && iy <= height - 0.5)
        sample_bilinear(inner, ix, iy, out.pixel(x, y));
      else
        sample_bilinear(outer, px * outer_scale + cx, py * outer_scale + cy, out.pixel(x, y));
    }
  }
  return out;
}

std::string video_encoder_name() {
  const AVCodec* codec = find_encoder();
  return codec != nullptr ? codec->name : "";
}

Status write_zoom_video(const std::string& path, const std::vector<std::string>& keyframes,
                        const VideoSettings& settings, const std::function<void(std::size_t, std::size_t)>& progress) {
  if (keyframes.size() < 2) return make_error("a zoom video needs at least 2 keyframes", path);
  if (settings.fps < 1 || settings.fps > 240) return make_error("the frame rate must be 1 to 240", path);
  if (!(settings.seconds > 0) || settings.seconds > 86400)
    return make_error("the length must be above 0 and at most 86400 seconds", path);
  return write_file_atomically(path, [&](std::FILE* out) { return encode(out, path, keyframes, settings, progress); });
}

}  // namespace glint::media

namespace glint::media {

std::string keyframe_zoom(double log10_zoom, int index, int frames, bool zoom_in) {
  const int halvings = zoom_in ? frames - 1 - index : index;
  const double exponent = log10_zoom - halvings * std::log10(2.0);
  // Mantissa and exponent written apart, as frame_zoom writes them, so any depth stays exact enough.
  const double whole = std::floor(exponent);
  char text[64];
  std::snprintf(text, sizeof text, "%.15fe%.0f", std::pow(10.0, exponent - whole), whole);
  return text;
}

}  // namespace glint::media
