//! The C ABI: every FMI 2.0 common and co-simulation function, typed with fmi-sys's
//! typedefs (checked at compile time against each `fmi2…TYPE`), each behind `catch_unwind`
//! so that a panic becomes fmi2Fatal with its message logged instead of aborting the host.

// Parameter names are those of the FMI 2.0 headers.
#![allow(non_snake_case)]

use std::ffi::{c_char, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};

use fmi_sys::fmi2::*;

mod cosim;
mod state;
mod values;

use super::instance::Instance;
use super::logger::{Log, Logger, Status};
use super::model::ModelType;

/// What an fmi2Component points to.
struct Slave {
    instance: Instance,
    /// Keeps the strings of the last fmi2GetString alive, as the standard asks.
    strings: Vec<CString>,
}

/// The importer's logger, called with the format "%s" so that '%' in a message is harmless.
struct CLogger {
    callback: unsafe extern "C" fn(
        fmi2ComponentEnvironment,
        fmi2String,
        fmi2Status,
        fmi2String,
        fmi2String,
        ...
    ),
    environment: fmi2ComponentEnvironment,
    name: CString,
}

impl Logger for CLogger {
    fn log(&self, status: Status, category: &str, message: &str) {
        let text = |s: &str| CString::new(s.replace('\0', " ")).expect("NULs replaced");
        let (category, message) = (text(category), text(message));
        // SAFETY: the importer gave this callback and environment for this instance; all
        // strings are NUL-terminated and outlive the call.
        unsafe {
            (self.callback)(
                self.environment,
                self.name.as_ptr(),
                status as fmi2Status,
                category.as_ptr(),
                c"%s".as_ptr(),
                message.as_ptr(),
            )
        }
    }
}

fn panic_message(p: Box<dyn std::any::Any + Send>) -> String {
    let text = p
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| p.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "a panic without a message".into());
    format!("internal error (panic): {text}")
}

/// Runs `body` on the instance behind `c`; a NULL component is refused, a panic is fatal.
fn with(c: fmi2Component, func: &str, body: impl FnOnce(&mut Slave) -> Status) -> fmi2Status {
    if c.is_null() {
        return Status::Error as fmi2Status;
    }
    // SAFETY: a non-NULL component is one fmi2Instantiate returned (the standard's
    // contract); it is freed only by fmi2FreeInstance.
    let slave = unsafe { &mut *(c as *mut Slave) };
    match catch_unwind(AssertUnwindSafe(|| body(&mut *slave))) {
        Ok(s) => s as fmi2Status,
        Err(p) => slave.instance.fatal(func, &panic_message(p)) as fmi2Status,
    }
}

/// A C array as a slice; `None` for NULL with n > 0 (n = 0 accepts NULL).
///
/// # Safety
/// A non-NULL `p` points to at least `n` valid elements.
unsafe fn slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    match (p.is_null(), n) {
        (_, 0) => Some(&[]),
        (true, _) => None,
        // SAFETY: per the caller's contract.
        (false, _) => Some(unsafe { std::slice::from_raw_parts(p, n) }),
    }
}

/// # Safety
/// As [`slice`], for writing.
unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    match (p.is_null(), n) {
        (_, 0) => Some(&mut []),
        (true, _) => None,
        // SAFETY: per the caller's contract.
        (false, _) => Some(unsafe { std::slice::from_raw_parts_mut(p, n) }),
    }
}

/// # Safety
/// A non-NULL `s` is a NUL-terminated string.
unsafe fn text<'a>(s: fmi2String) -> Option<Result<&'a str, std::str::Utf8Error>> {
    // SAFETY: per the caller's contract.
    (!s.is_null()).then(|| unsafe { CStr::from_ptr(s) }.to_str())
}

fn null(slave: &mut Slave, func: &str, what: &str, n: usize) -> Status {
    slave
        .instance
        .fail(func, format!("{what} is NULL with {n} elements"))
}

#[no_mangle]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

#[no_mangle]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

/// The body of `fmi2Instantiate` serving `models` (picked by GUID). The crate root exports
/// `fmi2Instantiate` with the crate's list of models, so that this glue knows none of them.
///
/// # Safety
/// FMI 2.0 contract: the strings are NUL-terminated or NULL, `functions` valid or NULL.
#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate(
    models: &'static [&'static ModelType],
    instanceName: fmi2String,
    fmuType: fmi2Type,
    fmuGUID: fmi2String,
    fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    let made = catch_unwind(|| {
        // SAFETY: per the FMI 2.0 contract stated above.
        let (name, guid, location) =
            unsafe { (text(instanceName), text(fmuGUID), text(fmuResourceLocation)) };
        let functions = unsafe { functions.as_ref() };
        let name = name.and_then(Result::ok).unwrap_or("");
        let logger = functions.and_then(|f| f.logger).map(|callback| {
            Box::new(CLogger {
                callback,
                environment: functions.map_or(std::ptr::null_mut(), |f| f.componentEnvironment),
                name: CString::new(name).unwrap_or_default(),
            }) as Box<dyn Logger>
        });
        let refuse = |log: Log, why: &str| {
            log.log(Status::Error, &format!("fmi2Instantiate: {why}"));
            std::ptr::null_mut()
        };
        let (guid, location) = match (guid, location.transpose()) {
            (Some(Ok(g)), Ok(l)) => (g, l),
            _ => {
                let why = "fmuGUID is NULL, or it or fmuResourceLocation is not UTF-8";
                return refuse(Log::new(logger, true), why);
            }
        };
        if fmuType != fmi2Type_fmi2CoSimulation {
            let log = Log::new(logger, true);
            return refuse(log, "only fmi2CoSimulation is supported");
        }
        if name.is_empty() {
            let log = Log::new(logger, true);
            return refuse(log, "instanceName is NULL or empty");
        }
        match Instance::new(models, guid, location, logger, loggingOn != 0) {
            Ok(instance) => {
                let slave = Box::new(Slave {
                    instance,
                    strings: Vec::new(),
                });
                Box::into_raw(slave) as fmi2Component
            }
            Err((log, why)) => refuse(log, &why),
        }
    });
    made.unwrap_or(std::ptr::null_mut())
}

/// # Safety
/// `c` is NULL or a component from fmi2Instantiate not yet freed.
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    if !c.is_null() {
        // SAFETY: per the contract; the box was made by fmi2Instantiate.
        let slave = unsafe { Box::from_raw(c as *mut Slave) };
        let _ = catch_unwind(AssertUnwindSafe(|| drop(slave)));
    }
}

/// # Safety
/// FMI 2.0 contract for `categories`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    const F: &str = "fmi2SetDebugLogging";
    with(c, F, |s| {
        // SAFETY: per the contract.
        let Some(raw) = (unsafe { slice(categories, nCategories) }) else {
            return null(s, F, "categories", nCategories);
        };
        let mut names = Vec::with_capacity(raw.len());
        for p in raw {
            match unsafe { text(*p) } {
                Some(Ok(n)) => names.push(n),
                _ => return s.instance.fail(F, "a category is NULL or not UTF-8"),
            }
        }
        s.instance.set_debug_logging(loggingOn != 0, &names)
    })
}

#[no_mangle]
pub extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    _toleranceDefined: fmi2Boolean,
    _tolerance: fmi2Real,
    startTime: fmi2Real,
    _stopTimeDefined: fmi2Boolean,
    _stopTime: fmi2Real,
) -> fmi2Status {
    with(c, "fmi2SetupExperiment", |s| {
        s.instance.setup_experiment(startTime)
    })
}

#[no_mangle]
pub extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    with(c, "fmi2EnterInitializationMode", |s| {
        s.instance.enter_initialization_mode()
    })
}

#[no_mangle]
pub extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    with(c, "fmi2ExitInitializationMode", |s| {
        s.instance.exit_initialization_mode()
    })
}

#[no_mangle]
pub extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    with(c, "fmi2Terminate", |s| s.instance.terminate())
}

#[no_mangle]
pub extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    with(c, "fmi2Reset", |s| s.instance.reset())
}

/// Each export has exactly the type of its `fmi2…TYPE` from the official headers.
macro_rules! typed {
    ($($f:path: $t:ident),* $(,)?) => { $(const _: $t = Some($f);)* };
}
typed!(
    fmi2GetTypesPlatform: fmi2GetTypesPlatformTYPE,
    fmi2GetVersion: fmi2GetVersionTYPE,
    fmi2SetDebugLogging: fmi2SetDebugLoggingTYPE,
    fmi2FreeInstance: fmi2FreeInstanceTYPE,
    fmi2SetupExperiment: fmi2SetupExperimentTYPE,
    fmi2EnterInitializationMode: fmi2EnterInitializationModeTYPE,
    fmi2ExitInitializationMode: fmi2ExitInitializationModeTYPE,
    fmi2Terminate: fmi2TerminateTYPE,
    fmi2Reset: fmi2ResetTYPE,
    values::fmi2GetReal: fmi2GetRealTYPE,
    values::fmi2GetInteger: fmi2GetIntegerTYPE,
    values::fmi2GetBoolean: fmi2GetBooleanTYPE,
    values::fmi2GetString: fmi2GetStringTYPE,
    values::fmi2SetReal: fmi2SetRealTYPE,
    values::fmi2SetInteger: fmi2SetIntegerTYPE,
    values::fmi2SetBoolean: fmi2SetBooleanTYPE,
    values::fmi2SetString: fmi2SetStringTYPE,
    state::fmi2GetFMUstate: fmi2GetFMUstateTYPE,
    state::fmi2SetFMUstate: fmi2SetFMUstateTYPE,
    state::fmi2FreeFMUstate: fmi2FreeFMUstateTYPE,
    state::fmi2SerializedFMUstateSize: fmi2SerializedFMUstateSizeTYPE,
    state::fmi2SerializeFMUstate: fmi2SerializeFMUstateTYPE,
    state::fmi2DeSerializeFMUstate: fmi2DeSerializeFMUstateTYPE,
    state::fmi2GetDirectionalDerivative: fmi2GetDirectionalDerivativeTYPE,
    cosim::fmi2SetRealInputDerivatives: fmi2SetRealInputDerivativesTYPE,
    cosim::fmi2GetRealOutputDerivatives: fmi2GetRealOutputDerivativesTYPE,
    cosim::fmi2DoStep: fmi2DoStepTYPE,
    cosim::fmi2CancelStep: fmi2CancelStepTYPE,
    cosim::fmi2GetStatus: fmi2GetStatusTYPE,
    cosim::fmi2GetRealStatus: fmi2GetRealStatusTYPE,
    cosim::fmi2GetIntegerStatus: fmi2GetIntegerStatusTYPE,
    cosim::fmi2GetBooleanStatus: fmi2GetBooleanStatusTYPE,
    cosim::fmi2GetStringStatus: fmi2GetStringStatusTYPE,
);

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi2::instance::Phase;
    use crate::models::linear_oscillator;
    use std::cell::RefCell;
    use std::rc::Rc;

    struct Sink(Rc<RefCell<Vec<(Status, String)>>>);
    impl Logger for Sink {
        fn log(&self, status: Status, _: &str, message: &str) {
            self.0.borrow_mut().push((status, message.to_string()));
        }
    }

    #[test]
    fn a_panic_becomes_fatal_with_its_message_logged() {
        let seen = Rc::new(RefCell::new(Vec::new()));
        let sink = Box::new(Sink(seen.clone()));
        let guid = linear_oscillator::TYPE.guid();
        static MODELS: [&ModelType; 1] = [&linear_oscillator::TYPE];
        let instance = Instance::new(&MODELS, guid, None, Some(sink), false).map_err(|(_, e)| e);
        let slave = Box::new(Slave {
            instance: instance.unwrap(),
            strings: Vec::new(),
        });
        let c = Box::into_raw(slave) as fmi2Component;
        let status = with(c, "fmi2DoStep", |_| panic!("boom"));
        assert_eq!(status, Status::Fatal as fmi2Status);
        assert_eq!(
            *seen.borrow(),
            [(
                Status::Fatal,
                "fmi2DoStep: internal error (panic): boom".into()
            )]
        );
        // After a fatal error nothing but freeing is allowed.
        assert_eq!(fmi2Reset(c), Status::Error as fmi2Status);
        // SAFETY: c came from Box::into_raw above and is freed once.
        let slave = unsafe { Box::from_raw(c as *mut Slave) };
        assert_eq!(slave.instance.phase(), Phase::Fatal);
        assert_eq!(
            with(std::ptr::null_mut(), "fmi2Reset", |_| Status::Ok),
            Status::Error as fmi2Status
        );
    }
}
