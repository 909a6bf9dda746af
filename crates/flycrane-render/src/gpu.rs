//! The GPU connection: a wgpu instance, the adapter it picked (on a machine without a GPU,
//! Mesa's software Vulkan, lavapipe), the device and its queue, and the renderer's errors.
//! A machine with no adapter at all gets an error that names the Debian packages to install,
//! never a panic; wgpu's validation errors are caught and returned, never left to panic.

use std::sync::{Arc, Mutex};

/// The depth buffer's format (the renderer's and every pipeline's that draws into it).
pub const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;

/// What to install where no adapter can be had (Debian and Ubuntu package names).
pub const SOFTWARE_RENDERER_HINT: &str = "install Mesa's software Vulkan renderer (lavapipe): \
`apt-get install mesa-vulkan-drivers libvulkan1` on Debian or Ubuntu";

/// What went wrong while rendering.
#[derive(Debug, thiserror::Error)]
pub enum RenderError {
    /// No adapter: no GPU and no software renderer.
    #[error("no graphics adapter found ({0}); {SOFTWARE_RENDERER_HINT}")]
    NoAdapter(String),
    /// The adapter would not give a device.
    #[error("the graphics adapter {adapter} refused a device: {message}")]
    Device {
        /// The adapter's name.
        adapter: String,
        /// wgpu's reason.
        message: String,
    },
    /// The picture size cannot be rendered.
    #[error("cannot render {width}x{height}: {reason}")]
    Size {
        /// Pixels.
        width: u32,
        /// Pixels.
        height: u32,
        /// Why not.
        reason: String,
    },
    /// wgpu reported an error (validation, out of memory, a lost device).
    #[error("the GPU reported an error: {0}")]
    Gpu(String),
    /// Reading the picture back failed.
    #[error("reading the picture back from the GPU failed: {0}")]
    Readback(String),
    /// The picture came back as one colour: something drew nothing.
    #[error("the rendered picture is a single colour; refusing to write a blank image")]
    Blank,
}

/// The limits the renderer asks for: wgpu's downlevel defaults, in the browser those of
/// WebGL2 (no compute, no storage buffers: the renderer uses neither).
fn required_limits() -> wgpu::Limits {
    if cfg!(target_arch = "wasm32") {
        wgpu::Limits::downlevel_webgl2_defaults()
    } else {
        wgpu::Limits::downlevel_defaults()
    }
}

/// What the renderer asks of an adapter: the fastest there is (a GPU before a software
/// renderer), able to present to `compatible_surface` where one is named.
pub fn adapter_options<'a, 'b>(
    compatible_surface: Option<&'a wgpu::Surface<'b>>,
) -> wgpu::RequestAdapterOptions<'a, 'b> {
    wgpu::RequestAdapterOptions {
        power_preference: wgpu::PowerPreference::HighPerformance,
        force_fallback_adapter: false,
        compatible_surface,
        apply_limit_buckets: false,
    }
}

/// An adapter, its device and queue.
pub struct Gpu {
    /// The instance (kept for surfaces: the viewer makes its window's surface from it).
    pub instance: wgpu::Instance,
    /// The adapter picked.
    pub adapter: wgpu::Adapter,
    /// The device.
    pub device: wgpu::Device,
    /// Its queue.
    pub queue: wgpu::Queue,
    /// Errors wgpu reported outside an error scope, kept until [`Gpu::take_error`].
    uncaptured: Arc<Mutex<Option<String>>>,
    /// The adapter's backend.
    backend: wgpu::Backend,
}

impl Gpu {
    /// Any adapter, without a surface: a GPU if there is one, else lavapipe (Vulkan) or
    /// llvmpipe (GL). `WGPU_BACKEND=vulkan|gl` picks the backend.
    pub fn headless() -> Result<Self, RenderError> {
        let mut desc = wgpu::InstanceDescriptor::new_without_display_handle_from_env();
        // No Vulkan validation layers (they are rarely installed and only warn); wgpu's own
        // validation always runs.
        desc.flags = wgpu::InstanceFlags::empty().with_env();
        let instance = wgpu::Instance::new(desc);
        let options = adapter_options(None);
        let adapter = pollster::block_on(instance.request_adapter(&options))
            .map_err(|e| RenderError::NoAdapter(e.to_string()))?;
        Self::from_adapter(instance, adapter)
    }

    /// The device and queue of `adapter` (the viewer picks its adapter for its surface).
    pub fn from_adapter(
        instance: wgpu::Instance,
        adapter: wgpu::Adapter,
    ) -> Result<Self, RenderError> {
        pollster::block_on(Self::from_adapter_async(instance, adapter))
    }

    /// [`Gpu::from_adapter`], awaiting the device: in the browser, WebGPU's requests are
    /// promises, which nothing on the page's thread may block on.
    pub async fn from_adapter_async(
        instance: wgpu::Instance,
        adapter: wgpu::Adapter,
    ) -> Result<Self, RenderError> {
        let info = adapter.get_info();
        let desc = wgpu::DeviceDescriptor {
            label: Some("flycrane"),
            required_features: wgpu::Features::empty(),
            required_limits: required_limits().using_resolution(adapter.limits()),
            experimental_features: wgpu::ExperimentalFeatures::disabled(),
            memory_hints: wgpu::MemoryHints::Performance,
            trace: wgpu::Trace::Off,
        };
        let (device, queue) =
            adapter
                .request_device(&desc)
                .await
                .map_err(|e| RenderError::Device {
                    adapter: info.name.clone(),
                    message: e.to_string(),
                })?;
        let uncaptured = Arc::new(Mutex::new(None));
        let sink = Arc::clone(&uncaptured);
        device.on_uncaptured_error(Arc::new(move |e: wgpu::Error| {
            if let Ok(mut slot) = sink.lock() {
                slot.get_or_insert_with(|| e.to_string());
            }
        }));
        // A lost device draws nothing more (a browser's GPU process can drop it): the next
        // frame fails with the reason instead of showing a blank canvas.
        let sink = Arc::clone(&uncaptured);
        device.set_device_lost_callback(move |reason, message| {
            if let Ok(mut slot) = sink.lock() {
                slot.get_or_insert_with(|| format!("the device was lost ({reason:?}): {message}"));
            }
        });
        Ok(Self {
            instance,
            adapter,
            device,
            queue,
            uncaptured,
            backend: info.backend,
        })
    }

    /// The browser's WebGPU, where it has an adapter (none where `navigator.gpu` is missing
    /// or gives none: the viewer then draws through WebGL2). On the web an adapter needs no
    /// surface: every WebGPU adapter can present to a canvas.
    #[cfg(target_arch = "wasm32")]
    pub async fn browser_webgpu() -> Result<Self, RenderError> {
        let mut desc = wgpu::InstanceDescriptor::new_without_display_handle();
        desc.backends = wgpu::Backends::BROWSER_WEBGPU;
        let instance = wgpu::Instance::new(desc);
        let options = adapter_options(None);
        let adapter = instance
            .request_adapter(&options)
            .await
            .map_err(|e| RenderError::NoAdapter(format!("WebGPU: {e}")))?;
        Self::from_adapter_async(instance, adapter).await
    }

    /// Whether this is the browser's WebGPU, whose error scopes and buffer maps complete only
    /// after the page's thread has returned to the browser.
    pub fn is_browser_webgpu(&self) -> bool {
        self.backend == wgpu::Backend::BrowserWebGpu
    }

    /// The adapter's name, type and backend, for the log: e.g. `llvmpipe (LLVM 15.0.6, 256
    /// bits) (Cpu, Vulkan)`.
    pub fn describe(&self) -> String {
        let info = self.adapter.get_info();
        // The browser's WebGPU names neither the adapter nor its driver.
        let name = if info.name.is_empty() {
            "unnamed adapter"
        } else {
            &info.name
        };
        let driver = format!("{} {}", info.driver, info.driver_info);
        match driver.trim() {
            "" => format!("{name} ({:?}, {:?})", info.device_type, info.backend),
            driver => format!(
                "{name} ({:?}, {:?}, driver {driver})",
                info.device_type, info.backend
            ),
        }
    }

    /// The first error wgpu reported outside an error scope since the last call, if any.
    pub fn take_error(&self) -> Option<String> {
        self.uncaptured.lock().ok().and_then(|mut e| e.take())
    }

    /// Runs `work` in a validation and out-of-memory error scope; the first error it caused
    /// becomes [`RenderError::Gpu`]. On the browser's WebGPU, whose scopes resolve only
    /// after the frame, `work` runs unscoped and its errors, reported to the device's
    /// uncaptured-error handler, fail the next call instead.
    pub fn checked<T>(
        &self,
        work: impl FnOnce() -> Result<T, RenderError>,
    ) -> Result<T, RenderError> {
        let scopes = (!self.is_browser_webgpu()).then(|| {
            let memory = self.device.push_error_scope(wgpu::ErrorFilter::OutOfMemory);
            (
                memory,
                self.device.push_error_scope(wgpu::ErrorFilter::Validation),
            )
        });
        let result = work();
        if let Some((memory, validation)) = scopes {
            let validation = pollster::block_on(validation.pop());
            let memory = pollster::block_on(memory.pop());
            if let Some(e) = validation.or(memory) {
                return Err(RenderError::Gpu(e.to_string()));
            }
        }
        if let Some(e) = self.take_error() {
            return Err(RenderError::Gpu(e));
        }
        result
    }
}
