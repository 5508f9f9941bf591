// One video file stepped frame by frame. Frame n is shown by seeking to the middle of its
// slot, (n + 1/2) / fps with the file's frame rate, so a frame whose time stamp is a little
// early or late is still the one shown. The file's frame rate is read while the video plays
// for a moment (requestVideoFrameCallback's mediaTime and presentedFrames), where the browser
// has it; otherwise the user enters it.
const kProbeFrames = 12; // frames watched to read the frame rate
const kProbe_ms = 2500; // and at most this long
const kSeek_ms = 5000; // a seek that takes longer has failed
const kPresent_ms = 1000; // how long a seeked frame may take to reach the screen

/// The video element `video` for stepping: { open(file), show(n), frameCount(fps), ... }.
export function createVideoFrames(video) {
  video.muted = true;
  video.playsInline = true;
  video.preload = 'auto';
  let url = null;

  // a seek resolves once seeked and its frame is on screen (a frame that was already shown
  // presents nothing new, so the callback is awaited only briefly)
  function seekTo(time_s) {
    return new Promise((resolve, reject) => {
      const timer = setTimeout(() => reject(new Error('the video did not show that frame')), kSeek_ms);
      let presented = !video.requestVideoFrameCallback;
      let seeked = false;
      const finish = () => {
        if (presented && seeked) {
          clearTimeout(timer);
          resolve();
        }
      };
      if (!presented) {
        video.requestVideoFrameCallback(() => {
          presented = true;
          finish();
        });
      }
      video.addEventListener(
        'seeked',
        () => {
          seeked = true;
          setTimeout(() => {
            presented = true;
            finish();
          }, kPresent_ms);
          finish();
        },
        { once: true },
      );
      video.currentTime = time_s;
    });
  }

  // the median time between frames while playing, as frames per second, or null
  async function probeFrameRate() {
    if (!video.requestVideoFrameCallback) return null;
    const times = [];
    await new Promise((resolve) => {
      const timer = setTimeout(resolve, kProbe_ms);
      const watch = (now, meta) => {
        times.push({ media_s: meta.mediaTime, frames: meta.presentedFrames });
        if (times.length >= kProbeFrames) {
          clearTimeout(timer);
          resolve();
        } else video.requestVideoFrameCallback(watch);
      };
      video.requestVideoFrameCallback(watch);
      video.play().catch(() => {
        clearTimeout(timer);
        resolve();
      });
    });
    video.pause();
    const steps = [];
    for (let i = 1; i < times.length; i++) {
      const frames = times[i].frames - times[i - 1].frames;
      const dt = times[i].media_s - times[i - 1].media_s;
      if (frames > 0 && dt > 0) steps.push(dt / frames);
    }
    if (steps.length < 3) return null;
    steps.sort((a, b) => a - b);
    return 1 / steps[Math.floor(steps.length / 2)];
  }

  // a recorded stream may not know its length until it has been read to the end
  async function learnDuration() {
    if (Number.isFinite(video.duration)) return;
    await seekTo(1e7).catch(() => {});
  }

  return {
    video,
    /// Opens a video File; resolves with {fps (or null), width, height, duration_s}.
    async open(file) {
      if (url) URL.revokeObjectURL(url);
      url = URL.createObjectURL(file);
      video.src = url;
      await new Promise((resolve, reject) => {
        video.addEventListener('loadeddata', resolve, { once: true });
        video.addEventListener('error', () => reject(new Error('this browser cannot play that video')), {
          once: true,
        });
      });
      await learnDuration();
      await seekTo(0);
      const fps = await probeFrameRate();
      await seekTo(0);
      return { fps, width: video.videoWidth, height: video.videoHeight, duration_s: video.duration };
    },
    /// The number of frames at `fps` frames per second in the file.
    frameCount(fps) {
      return Number.isFinite(video.duration) ? Math.max(1, Math.round(video.duration * fps)) : 1;
    },
    /// Shows frame n at `fps`; resolves when it is on screen.
    show(n, fps) {
      return seekTo((n + 0.5) / fps);
    },
  };
}
