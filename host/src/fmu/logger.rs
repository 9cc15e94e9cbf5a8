//! The Rust side of the FMI 2.0 logger callback: the C shim `csrc/logger.c` formats each
//! printf-style message and calls `sink` with the text; the messages are collected per slave
//! (and printed to stderr when the slave is verbose). Also the memory callbacks (calloc/free).

use std::collections::VecDeque;
use std::ffi::CStr;
use std::os::raw::{c_char, c_int, c_void};
use std::sync::Mutex;

use fmu_core::types::{fmi2CallbackFunctions, fmi2Status};

use super::error::LogMessage;

/// The non-variadic function the C shim forwards to.
type SinkFn = unsafe extern "C" fn(
    ctx: *mut c_void,
    instance: *const c_char,
    status: c_int,
    category: *const c_char,
    text: *const c_char,
);

/// Layout shared with `seedsim_logger_env` in `csrc/logger.c`.
#[repr(C)]
struct LoggerEnv {
    sink: SinkFn,
    ctx: *mut c_void,
}

extern "C" {
    /// The variadic logger defined in `csrc/logger.c`.
    fn seedsim_fmi2_logger(
        env: *mut c_void,
        instance: *const c_char,
        status: fmi2Status,
        category: *const c_char,
        message: *const c_char,
        ...
    );
    fn calloc(n: usize, size: usize) -> *mut c_void;
    fn free(p: *mut c_void);
}

/// How many messages a slave's log keeps (the oldest are dropped first), so a long run with
/// debug logging on does not grow without bound.
pub const KEPT_MESSAGES: usize = 10_000;

/// The messages of one slave. Thread-safe: an FMU may log from a worker thread.
#[derive(Debug, Default)]
pub struct MessageLog {
    inner: Mutex<Kept>,
    verbose: bool,
}

#[derive(Debug, Default)]
struct Kept {
    /// Messages ever logged.
    total: usize,
    /// The last ones, at most [`KEPT_MESSAGES`].
    last: VecDeque<LogMessage>,
}

impl MessageLog {
    /// A log that also prints every message to stderr when `verbose`.
    pub fn new(verbose: bool) -> Self {
        Self { inner: Mutex::new(Kept::default()), verbose }
    }

    fn kept(&self) -> std::sync::MutexGuard<'_, Kept> {
        self.inner.lock().unwrap_or_else(|e| e.into_inner())
    }

    fn push(&self, m: LogMessage) {
        if self.verbose {
            eprintln!("[debug] {} {}: {}", m.instance, m.category, m);
        }
        let mut k = self.kept();
        k.total += 1;
        if k.last.len() == KEPT_MESSAGES {
            k.last.pop_front();
        }
        k.last.push_back(m);
    }

    /// Number of messages logged so far (including those no longer kept).
    pub fn len(&self) -> usize {
        self.kept().total
    }

    /// Whether nothing has been logged.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// A copy of the kept messages from number `from` (counting from 0) on.
    pub fn since(&self, from: usize) -> Vec<LogMessage> {
        let k = self.kept();
        let first = k.total - k.last.len();
        k.last.iter().skip(from.saturating_sub(first)).cloned().collect()
    }

    /// The last `n` messages of status Warning or worse.
    pub fn last_problems(&self, n: usize) -> Vec<LogMessage> {
        let k = self.kept();
        let mut out: Vec<LogMessage> =
            k.last.iter().rev().filter(|x| x.status >= fmi2Status::fmi2Warning).take(n).cloned().collect();
        out.reverse();
        out
    }
}

unsafe fn text(p: *const c_char) -> String {
    if p.is_null() {
        String::new()
    } else {
        // SAFETY: the FMU passes NUL-terminated strings (the shim passes its own buffer).
        unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
    }
}

fn status_from(s: c_int) -> fmi2Status {
    match s {
        0 => fmi2Status::fmi2OK,
        1 => fmi2Status::fmi2Warning,
        2 => fmi2Status::fmi2Discard,
        3 => fmi2Status::fmi2Error,
        5 => fmi2Status::fmi2Pending,
        _ => fmi2Status::fmi2Fatal,
    }
}

/// The function the C shim calls with the formatted text. `ctx` is a `*const MessageLog`.
unsafe extern "C" fn sink(
    ctx: *mut c_void,
    instance: *const c_char,
    status: c_int,
    category: *const c_char,
    msg: *const c_char,
) {
    if ctx.is_null() {
        return;
    }
    // No panic may unwind into the FMU's C frames.
    let _ = std::panic::catch_unwind(|| {
        // SAFETY: ctx is the MessageLog owned by the Callbacks that outlive the instance.
        let log = unsafe { &*(ctx as *const MessageLog) };
        let mut text_ = unsafe { text(msg) };
        if !(0..=5).contains(&status) {
            text_ = format!("(invalid status {status}) {text_}");
        }
        log.push(LogMessage {
            instance: unsafe { text(instance) },
            status: status_from(status),
            category: unsafe { text(category) },
            text: text_,
        });
    });
}

/// Converts a status returned by an FMI function; an out-of-range value counts as Fatal.
pub fn status_of(raw: c_int) -> fmi2Status {
    status_from(raw)
}

/// The callback functions handed to one fmi2Instantiate, with the log they fill. Must outlive
/// the instance (the standard fixes the callbacks from Instantiate to FreeInstance), so it is
/// boxed and owned by the slave.
pub struct Callbacks {
    /// The messages.
    pub log: Box<MessageLog>,
    _env: Box<LoggerEnv>,
    functions: Box<fmi2CallbackFunctions>,
}

impl Callbacks {
    /// Callbacks collecting into a new log.
    pub fn new(verbose: bool) -> Self {
        let log = Box::new(MessageLog::new(verbose));
        let mut env = Box::new(LoggerEnv { sink, ctx: (&*log as *const MessageLog) as *mut c_void });
        let functions = Box::new(fmi2CallbackFunctions {
            logger: Some(seedsim_fmi2_logger),
            allocateMemory: Some(calloc),
            freeMemory: Some(free),
            stepFinished: None,
            componentEnvironment: (&mut *env as *mut LoggerEnv) as *mut c_void,
        });
        Self { log, _env: env, functions }
    }

    /// The pointer to pass to fmi2Instantiate.
    pub fn functions(&self) -> *const fmi2CallbackFunctions {
        &*self.functions
    }
}

impl std::fmt::Debug for Callbacks {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Callbacks").field("messages", &self.log.len()).finish()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_c_shim_formats_and_forwards() {
        let cb = Callbacks::new(false);
        let f = unsafe { &*cb.functions() };
        let logger = f.logger.unwrap();
        unsafe {
            logger(
                f.componentEnvironment,
                c"inst".as_ptr(),
                fmi2Status::fmi2Warning,
                c"logStatusWarning".as_ptr(),
                c"x = %d, %s".as_ptr(),
                42 as c_int,
                c"ok".as_ptr(),
            );
        }
        let long = "y".repeat(5000);
        let long_c = std::ffi::CString::new(long.clone()).unwrap();
        unsafe {
            logger(
                f.componentEnvironment,
                c"inst".as_ptr(),
                fmi2Status::fmi2OK,
                c"logAll".as_ptr(),
                c"%s!".as_ptr(),
                long_c.as_ptr(),
            )
        };
        let m = cb.log.since(0);
        assert_eq!(m.len(), 2);
        assert_eq!(m[0].text, "x = 42, ok");
        assert_eq!(m[0].status, fmi2Status::fmi2Warning);
        assert_eq!(m[0].instance, "inst");
        assert_eq!(m[1].text, format!("{long}!"));
        assert_eq!(cb.log.last_problems(5).len(), 1);
    }
}
