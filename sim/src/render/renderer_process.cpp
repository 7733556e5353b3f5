// Both sides of a renderer process. The two talk over a SOCK_SEQPACKET socket pair (one small
// message per request and per reply, so message boundaries need no framing of ours) and share
// three memfd files: the request's payload (cameras, poses, meshes) written by this side, and the
// depth and colour views written by the worker, which renders straight into them.
//
// Each payload is a sequence of fields, each starting on an 8-byte boundary; arrays carry their
// element counts before their bytes. Both sides are the same program version (the worker is built
// with the library), so the layout has no version field.
#include "mvskel/sim/render/renderer_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/mman.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <system_error>
#include <thread>
#include <vector>

#include "mvskel/core/error.hpp"
#include "render/rig_camera_views.hpp"

extern char** environ;

namespace mvskel::sim::render {

namespace {

[[noreturn]] void throw_errno(const std::string& what) { throw std::system_error(errno, std::generic_category(), what); }

// A memfd file mapped into this process. Either side may grow it (ftruncate); the other side
// maps the new size when a message says it needs more than it has mapped.
class SharedMemory {
 public:
  SharedMemory() = default;
  explicit SharedMemory(int fd) : fd_(fd) {}
  static SharedMemory create(const char* name) {
    const int fd = memfd_create(name, MFD_CLOEXEC);
    if (fd < 0) throw_errno(std::string("memfd_create ") + name);
    return SharedMemory(fd);
  }
  ~SharedMemory() {
    unmap();
    if (fd_ >= 0) ::close(fd_);
  }
  SharedMemory(SharedMemory&& o) noexcept
      : fd_(std::exchange(o.fd_, -1)), data_(std::exchange(o.data_, nullptr)), mapped_(std::exchange(o.mapped_, 0)) {}
  SharedMemory& operator=(SharedMemory&& o) noexcept {
    std::swap(fd_, o.fd_);
    std::swap(data_, o.data_);
    std::swap(mapped_, o.mapped_);
    return *this;
  }

  // Makes the file at least `bytes` long (doubling, so that a growing stream remaps rarely) and
  // maps all of it.
  void grow_to(std::size_t bytes) {
    if (bytes <= mapped_) return;
    const std::size_t page = static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
    const std::size_t size = (std::max(bytes, 2 * mapped_) + page - 1) / page * page;
    if (ftruncate(fd_, static_cast<off_t>(size)) != 0) throw_errno("growing shared memory to " + std::to_string(size) + " bytes");
    map(size);
  }

  // Maps at least `bytes` of a file the other side has grown.
  void map_at_least(std::size_t bytes) {
    if (bytes <= mapped_) return;
    struct stat st {};
    if (fstat(fd_, &st) != 0) throw_errno("fstat of shared memory");
    if (static_cast<std::size_t>(st.st_size) < bytes)
      throw std::runtime_error("shared memory holds " + std::to_string(st.st_size) + " bytes, a message needs " +
                               std::to_string(bytes));
    map(static_cast<std::size_t>(st.st_size));
  }

  std::uint8_t* data() const { return data_; }
  int fd() const { return fd_; }

 private:
  void map(std::size_t size) {
    unmap();
    void* p = mmap(nullptr, size, PROT_READ | PROT_WRITE, MAP_SHARED, fd_, 0);
    if (p == MAP_FAILED) throw_errno("mapping " + std::to_string(size) + " bytes of shared memory");
    data_ = static_cast<std::uint8_t*>(p);
    mapped_ = size;
  }
  void unmap() {
    if (data_ != nullptr) munmap(data_, mapped_);
    data_ = nullptr;
    mapped_ = 0;
  }

  int fd_ = -1;
  std::uint8_t* data_ = nullptr;
  std::size_t mapped_ = 0;
};

constexpr std::size_t align8(std::size_t n) { return (n + 7) / 8 * 8; }

class PayloadWriter {
 public:
  explicit PayloadWriter(SharedMemory& memory) : memory_(memory) {}
  template <class T>
  void put(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    put_bytes(&value, sizeof(T));
  }
  template <class T>
  void put_array(const std::vector<T>& values) {
    put<std::uint64_t>(values.size());
    put_bytes(values.data(), values.size() * sizeof(T));
  }
  void put_bytes(const void* bytes, std::size_t n) {
    at_ = align8(at_);
    memory_.grow_to(at_ + n);
    if (n > 0) std::memcpy(memory_.data() + at_, bytes, n);
    at_ += n;
  }
  std::size_t size() const { return at_; }

 private:
  SharedMemory& memory_;
  std::size_t at_ = 0;
};

// Reads what PayloadWriter wrote; a field past the payload's end is an error, never a read past it.
class PayloadReader {
 public:
  PayloadReader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  template <class T>
  T get() {
    T value;
    std::memcpy(&value, take(sizeof(T)), sizeof(T));
    return value;
  }
  template <class T>
  void get_array(std::vector<T>& out) {
    const auto n = get<std::uint64_t>();
    if (n > size_ / std::max<std::size_t>(sizeof(T), 1)) throw std::runtime_error("render request: an array runs past its payload");
    const std::uint8_t* bytes = take(n * sizeof(T));
    out.resize(n);
    // Eigen::Vector3f has no trivial copy-assignment but is three packed floats (put_mesh checks).
    if (n > 0) std::memcpy(static_cast<void*>(out.data()), bytes, n * sizeof(T));
  }

 private:
  const std::uint8_t* take(std::size_t n) {
    at_ = align8(at_);
    if (at_ > size_ || n > size_ - at_) throw std::runtime_error("render request: a field runs past its payload");
    const std::uint8_t* p = data_ + at_;
    at_ += n;
    return p;
  }
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t at_ = 0;
};

enum class Op : std::uint32_t { Start = 1, SetScene = 2, RenderDepth = 3, RenderColour = 4 };
enum class Status : std::uint32_t { Ok = 0, InputError = 1, Failure = 2 };

struct RequestHeader {
  Op op;
  std::uint32_t reserved = 0;
  std::uint64_t payload_bytes = 0;
};

struct ReplyHeader {
  Status status = Status::Ok;
  std::uint32_t reserved = 0;
  std::uint64_t view_bytes = 0;  // bytes of the view written into the pass's shared memory
};
constexpr std::size_t kMaxReplyMessage = 16 * 1024;  // an error message or the context's description

struct StartRequest {
  double near_m, far_m;
  std::uint8_t cull_back_faces;
  Rgb8 background;
  GlApi api;
};

// The views' images, in field order, packed into their pass's shared memory.
constexpr std::array<int, 5> kDepthViewTypes = {CV_32FC1, CV_32FC1, CV_32FC1, CV_16UC1, CV_8UC1};
constexpr std::array<int, 4> kColourViewTypes = {CV_8UC3, CV_32FC1, CV_16UC1, CV_8UC1};
std::array<cv::Mat*, 5> images_of(DepthView& v) { return {&v.depth_m, &v.cos_incidence, &v.albedo, &v.instance, &v.part}; }
std::array<cv::Mat*, 4> images_of(ColourView& v) { return {&v.bgr, &v.depth_m, &v.instance, &v.part}; }

// Bytes of a view of w x h pixels, each image starting on a 64-byte boundary.
template <std::size_t N>
std::size_t view_bytes(const std::array<int, N>& types, int w, int h) {
  std::size_t at = 0;
  for (int type : types) at = (at + 63) / 64 * 64 + static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * CV_ELEM_SIZE(type);
  return at;
}

// Points the view's Mats at their places in `base` (no copy).
template <std::size_t N, class View>
void wrap_view(const std::array<int, N>& types, std::uint8_t* base, int w, int h, View& view) {
  std::size_t at = 0;
  const auto images = images_of(view);
  for (std::size_t i = 0; i < N; ++i) {
    at = (at + 63) / 64 * 64;
    *images[i] = cv::Mat(h, w, types[i], base + at);
    at += static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * CV_ELEM_SIZE(types[i]);
  }
}

void put_camera(PayloadWriter& w, const core::PinholeCamera& c, const core::Isometry3& T_world_camera) {
  w.put(c.width_px);
  w.put(c.height_px);
  for (double x : {c.fx_px, c.fy_px, c.cx_px, c.cy_px, c.distortion.k1, c.distortion.k2, c.distortion.p1, c.distortion.p2,
                   c.distortion.k3})
    w.put(x);
  const Eigen::Matrix4d m = T_world_camera.matrix();
  w.put_bytes(m.data(), sizeof(double) * 16);
}

core::PinholeCamera get_camera(PayloadReader& r, core::Isometry3& T_world_camera) {
  core::PinholeCamera c;
  c.width_px = r.get<int>();
  c.height_px = r.get<int>();
  for (double* x : {&c.fx_px, &c.fy_px, &c.cx_px, &c.cy_px, &c.distortion.k1, &c.distortion.k2, &c.distortion.p1,
                    &c.distortion.p2, &c.distortion.k3})
    *x = r.get<double>();
  Eigen::Matrix4d m;
  for (int i = 0; i < 16; ++i) m.data()[i] = r.get<double>();
  T_world_camera.matrix() = m;
  return c;
}

void put_mesh(PayloadWriter& w, const TriangleMesh& m) {
  static_assert(sizeof(Eigen::Vector3f) == 12 && sizeof(Rgb8) == 3 && sizeof(core::BodyPart) == 1);
  w.put_array(m.positions_m);
  w.put_array(m.normals);
  w.put_array(m.colours);
  w.put_array(m.parts);
  w.put_array(m.indices);
}

void get_mesh(PayloadReader& r, TriangleMesh& m) {
  r.get_array(m.positions_m);
  r.get_array(m.normals);
  r.get_array(m.colours);
  r.get_array(m.parts);
  r.get_array(m.indices);
}

void put_people(PayloadWriter& w, std::span<const PersonMeshRef> people) {
  w.put<std::uint64_t>(people.size());
  for (const PersonMeshRef& p : people) {
    if (p.mesh == nullptr) throw core::InputError("person " + std::to_string(p.person_id) + " has no mesh");
    w.put<std::int32_t>(p.person_id);
    put_mesh(w, *p.mesh);
  }
}

// The worker's state between requests.
struct Worker {
  SharedMemory request, depth, colour;
  std::optional<Renderer> renderer;
  std::vector<TriangleMesh> meshes;  // the people of the current request, reused
  std::vector<PersonMeshRef> people;
  DepthView depth_view;
  ColourView colour_view;

  Renderer& started() {
    if (!renderer) throw std::runtime_error("render worker: a request came before Start");
    return *renderer;
  }

  void read_people(PayloadReader& r) {
    const auto n = r.get<std::uint64_t>();
    if (n > 65535) throw std::runtime_error("render request: " + std::to_string(n) + " people");
    if (meshes.size() < n) meshes.resize(n);
    people.clear();
    for (std::size_t i = 0; i < n; ++i) {
      const auto id = r.get<std::int32_t>();
      get_mesh(r, meshes[i]);
      people.push_back({id, &meshes[i]});
    }
  }

  // Renders one pass straight into its shared memory; returns the bytes written.
  template <std::size_t N, class View, class Render>
  std::size_t render_into(SharedMemory& memory, const std::array<int, N>& types, PayloadReader& r, View& view,
                          Render render) {
    core::Isometry3 T_world_camera;
    const core::PinholeCamera camera = get_camera(r, T_world_camera);
    read_people(r);
    // A camera without pixels gets no memory: the Renderer rejects it with its own message.
    const bool has_pixels = camera.width_px > 0 && camera.height_px > 0;
    const std::size_t bytes = has_pixels ? view_bytes(types, camera.width_px, camera.height_px) : 0;
    memory.grow_to(bytes);
    if (has_pixels) wrap_view(types, memory.data(), camera.width_px, camera.height_px, view);
    std::array<std::uint8_t*, N> placed{};
    const auto images = images_of(view);
    for (std::size_t i = 0; i < N; ++i) placed[i] = images[i]->data;
    render(camera, T_world_camera, view);
    // The Renderer writes into Mats of the right size and type without reallocating them; should
    // it ever reallocate, the image is copied to where the other side reads it.
    for (std::size_t i = 0; i < N; ++i)
      if (images[i]->data != placed[i]) {
        cv::Mat target(camera.height_px, camera.width_px, types[i], placed[i]);
        images[i]->copyTo(target);
      }
    return bytes;
  }

  std::size_t handle(Op op, PayloadReader& r, std::string& message) {
    switch (op) {
      case Op::Start: {
        const auto s = r.get<StartRequest>();
        RendererOptions options;
        options.near_m = s.near_m;
        options.far_m = s.far_m;
        options.cull_back_faces = s.cull_back_faces != 0;
        options.background = s.background;
        renderer.emplace(options, create_gl_context(s.api));
        message = renderer->context_description();
        return 0;
      }
      case Op::SetScene: {
        const auto n = r.get<std::uint64_t>();
        if (n > 1'000'000) throw std::runtime_error("render request: " + std::to_string(n) + " scene meshes");
        std::vector<TriangleMesh> scene(n);
        for (TriangleMesh& m : scene) get_mesh(r, m);
        started().set_scene_meshes(scene);
        return 0;
      }
      case Op::RenderDepth:
        return render_into(depth, kDepthViewTypes, r, depth_view, [&](const auto& c, const auto& T, DepthView& v) {
          started().render_depth(c, T, people, v);
        });
      case Op::RenderColour:
        return render_into(colour, kColourViewTypes, r, colour_view, [&](const auto& c, const auto& T, ColourView& v) {
          started().render_colour(c, T, people, v);
        });
    }
    throw std::runtime_error("render worker: unknown request " + std::to_string(static_cast<unsigned>(op)));
  }
};

bool send_all(int socket, const void* bytes, std::size_t n) {
  for (;;) {
    const ssize_t sent = ::send(socket, bytes, n, MSG_NOSIGNAL);
    if (sent == static_cast<ssize_t>(n)) return true;
    if (sent < 0 && errno == EINTR) continue;
    return false;
  }
}

// One message into `buffer`; its length, 0 at end-of-file, -1 on error.
ssize_t receive(int socket, void* buffer, std::size_t n) {
  for (;;) {
    const ssize_t got = ::recv(socket, buffer, n, 0);
    if (got < 0 && errno == EINTR) continue;
    return got;
  }
}

std::string describe_exit(int status) {
  if (WIFEXITED(status)) return "exited with status " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return std::string("was killed by signal ") + strsignal(WTERMSIG(status));
  return "stopped";
}

}  // namespace

std::filesystem::path render_worker_path() {
  namespace fs = std::filesystem;
  constexpr const char* kName = "mvskel-render-worker";
  if (const char* env = std::getenv("MVSKEL_RENDER_WORKER"); env != nullptr && *env != '\0') {
    if (!fs::exists(env))
      throw core::InputError(std::string("MVSKEL_RENDER_WORKER = ") + env + ": no such file (the renderer process's program)");
    return env;
  }
  std::vector<fs::path> tried;
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) tried.push_back(self.parent_path() / kName);
  tried.push_back(fs::path(MVSKEL_BINARY_DIR) / "bin" / kName);
  for (const fs::path& p : tried)
    if (fs::exists(p)) return p;
  std::string places;
  for (const fs::path& p : tried) places += (places.empty() ? "" : ", ") + p.string();
  throw std::runtime_error(std::string("the renderer process's program ") + kName + " is in none of: " + places +
                           " (build it, or set MVSKEL_RENDER_WORKER)");
}

struct RendererProcess::Impl {
  pid_t pid = -1;
  int socket = -1;
  SharedMemory request, depth, colour;
  std::string description;
  std::string end_reason = "the renderer process has ended";
  std::vector<char> reply_buffer = std::vector<char>(sizeof(ReplyHeader) + kMaxReplyMessage);

  Impl(const RendererOptions& options, GlApi api) {
    const std::filesystem::path program = render_worker_path();
    int pair[2];
    if (socketpair(AF_UNIX, SOCK_SEQPACKET | SOCK_CLOEXEC, 0, pair) != 0) throw_errno("socketpair");
    socket = pair[0];
    request = SharedMemory::create("mvskel-render-request");
    depth = SharedMemory::create("mvskel-render-depth");
    colour = SharedMemory::create("mvskel-render-colour");

    // The worker's descriptors go above every one of ours, so that no dup2 maps a descriptor onto
    // itself (which would leave its close-on-exec flag set); everything above them is closed there.
    const int base = std::max({pair[1], request.fd(), depth.fd(), colour.fd()}) + 1;
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    const int sources[4] = {pair[1], request.fd(), depth.fd(), colour.fd()};
    for (int i = 0; i < 4; ++i) posix_spawn_file_actions_adddup2(&actions, sources[i], base + i);
    posix_spawn_file_actions_addclosefrom_np(&actions, base + 4);
    std::vector<std::string> args = {program.string(),           "--socket", std::to_string(base),
                                     "--request",                std::to_string(base + 1),
                                     "--depth",                  std::to_string(base + 2),
                                     "--colour",                 std::to_string(base + 3),
                                     "--parent",                 std::to_string(getpid())};
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    const int spawned = posix_spawn(&pid, program.c_str(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    ::close(pair[1]);
    if (spawned != 0) {
      ::close(socket);
      socket = -1;
      pid = -1;
      throw std::system_error(spawned, std::generic_category(), "starting " + program.string());
    }

    PayloadWriter w(request);
    w.put(StartRequest{options.near_m, options.far_m, static_cast<std::uint8_t>(options.cull_back_faces), options.background, api});
    try {
      description = call(Op::Start, w.size()).second;
    } catch (...) {
      stop();
      throw;
    }
  }

  ~Impl() { stop(); }

  void stop() {
    if (socket >= 0) ::close(socket);
    socket = -1;
    if (pid <= 0) return;
    // The worker ends at end-of-file on its socket; one stuck in a driver gets SIGKILL.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    int status = 0;
    while (waitpid(pid, &status, WNOHANG) == 0) {
      if (std::chrono::steady_clock::now() > deadline) {
        kill(pid, SIGKILL);
        waitpid(pid, &status, 0);
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    pid = -1;
  }

  // The worker stopped answering: closes the socket (the worker ends at end-of-file if it is
  // still there), reaps it, and keeps why for this and every later call.
  [[noreturn]] void fail_ended() {
    const std::string who = "the renderer process (pid " + std::to_string(pid) + ")";
    ::close(socket);
    socket = -1;
    end_reason = who + " stopped answering";
    int status = 0;
    for (int i = 0; i < 500 && pid > 0; ++i) {
      const pid_t r = waitpid(pid, &status, WNOHANG);
      if (r == pid) {
        end_reason = who + " " + describe_exit(status);
        pid = -1;
      } else if (r < 0) {
        break;
      } else {
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
      }
    }
    throw std::runtime_error(end_reason);
  }

  // Sends a request whose payload is in `request`; returns the view's bytes and the message.
  std::pair<std::size_t, std::string> call(Op op, std::size_t payload_bytes) {
    if (socket < 0) throw std::runtime_error(end_reason);
    const RequestHeader header{op, 0, payload_bytes};
    if (!send_all(socket, &header, sizeof header)) fail_ended();
    const ssize_t got = receive(socket, reply_buffer.data(), reply_buffer.size());
    if (got < static_cast<ssize_t>(sizeof(ReplyHeader))) fail_ended();
    ReplyHeader reply;
    std::memcpy(&reply, reply_buffer.data(), sizeof reply);
    std::string message(reply_buffer.data() + sizeof reply, static_cast<std::size_t>(got) - sizeof reply);
    if (reply.status == Status::InputError) throw core::InputError(message);
    if (reply.status != Status::Ok) throw std::runtime_error("renderer process (pid " + std::to_string(pid) + "): " + message);
    return {reply.view_bytes, message};
  }

  template <std::size_t N, class View>
  void render(Op op, SharedMemory& memory, const std::array<int, N>& types, const core::PinholeCamera& camera,
              const core::Isometry3& T_world_camera, std::span<const PersonMeshRef> people, View& out) {
    PayloadWriter w(request);
    put_camera(w, camera, T_world_camera);
    put_people(w, people);
    const std::size_t bytes = call(op, w.size()).first;
    memory.map_at_least(bytes);
    wrap_view(types, memory.data(), camera.width_px, camera.height_px, out);
  }
};

RendererProcess::RendererProcess(RendererOptions options, GlApi api) : impl_(std::make_unique<Impl>(options, api)) {}
RendererProcess::~RendererProcess() = default;
RendererProcess::RendererProcess(RendererProcess&&) noexcept = default;
RendererProcess& RendererProcess::operator=(RendererProcess&&) noexcept = default;

void RendererProcess::set_scene_meshes(std::span<const TriangleMesh> meshes) {
  PayloadWriter w(impl_->request);
  w.put<std::uint64_t>(meshes.size());
  for (const TriangleMesh& m : meshes) put_mesh(w, m);
  impl_->call(Op::SetScene, w.size());
}

void RendererProcess::render_depth(const core::PinholeCamera& camera, const core::Isometry3& T_world_camera,
                                   std::span<const PersonMeshRef> people, DepthView& out) {
  impl_->render(Op::RenderDepth, impl_->depth, kDepthViewTypes, camera, T_world_camera, people, out);
}

void RendererProcess::render_colour(const core::PinholeCamera& camera, const core::Isometry3& T_world_camera,
                                    std::span<const PersonMeshRef> people, ColourView& out) {
  impl_->render(Op::RenderColour, impl_->colour, kColourViewTypes, camera, T_world_camera, people, out);
}

DepthView RendererProcess::render_depth(const core::RigCamera& camera, std::span<const PersonMeshRef> people) {
  return rig_depth_view(*this, camera, people);
}

ColourView RendererProcess::render_colour(const core::RigCamera& camera, std::span<const PersonMeshRef> people) {
  return rig_colour_view(*this, camera, people);
}

std::string RendererProcess::context_description() const { return impl_->description; }
pid_t RendererProcess::pid() const { return impl_->pid; }

int serve_renderer_process(int socket_fd, int request_fd, int depth_fd, int colour_fd) {
  Worker worker{SharedMemory(request_fd), SharedMemory(depth_fd), SharedMemory(colour_fd), {}, {}, {}, {}, {}};
  std::vector<char> reply(sizeof(ReplyHeader) + kMaxReplyMessage);
  for (;;) {
    RequestHeader header{};
    const ssize_t got = receive(socket_fd, &header, sizeof header);
    if (got == 0) return 0;  // the other side closed: done
    if (got != static_cast<ssize_t>(sizeof header)) return 1;
    ReplyHeader answer;
    std::string message;
    try {
      worker.request.map_at_least(header.payload_bytes);
      PayloadReader r(worker.request.data(), header.payload_bytes);
      answer.view_bytes = worker.handle(header.op, r, message);
    } catch (const core::InputError& e) {
      answer.status = Status::InputError;
      message = e.what();
    } catch (const std::exception& e) {
      answer.status = Status::Failure;
      message = e.what();
    }
    message.resize(std::min(message.size(), kMaxReplyMessage));
    std::memcpy(reply.data(), &answer, sizeof answer);
    std::memcpy(reply.data() + sizeof answer, message.data(), message.size());
    if (!send_all(socket_fd, reply.data(), sizeof answer + message.size())) return 1;
  }
}

}  // namespace mvskel::sim::render
