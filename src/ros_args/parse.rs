//! Splitting a command line into the program's arguments and the ROS arguments of its
//! `--ros-args` sections, each option checked as rcl checks it.

use std::path::PathBuf;

use super::args::{LogLevel, Parsed};
use super::error::{invalid_value, RosArgsError};
use super::names::{absolute_name_problem, remapped_namespace, remapped_node_name};
use super::rules::{parse_param_rule, parse_remap_rule};
use super::{ENCLAVE_MAX_LENGTH, ROOT_NAMESPACE, ROS_ARGS_END, ROS_ARGS_FLAG};
use crate::params::NODE_NAME;

/// The logging flags that take no value.
const LOG_FLAGS: &[&str] = &[
    "--enable-rosout-logs",
    "--disable-rosout-logs",
    "--enable-stdout-logs",
    "--disable-stdout-logs",
    "--enable-external-lib-logs",
    "--disable-external-lib-logs",
];

/// The options that take a value, and the section markers.
const VALUE_OPTIONS: &[&str] = &[
    ROS_ARGS_FLAG,
    ROS_ARGS_END,
    "-p",
    "--param",
    "--params-file",
    "-r",
    "--remap",
    "--log-level",
    "--log-config-file",
    "--log-file-name",
    "-e",
    "--enclave",
];

/// Every option a section knows, for "did you mean" and for spotting a missing value.
fn known_options() -> impl Iterator<Item = &'static str> {
    VALUE_OPTIONS.iter().chain(LOG_FLAGS).copied()
}

/// Split a command line (without argv\[0\]) into the program's own arguments and the ROS
/// arguments, validating the latter; see the module docs for the grammar.
pub fn parse(args: &[String]) -> Result<Parsed, RosArgsError> {
    let mut parsed = Parsed::default();
    let mut in_section = false;
    let mut i = 0;
    while i < args.len() {
        let arg = args[i].as_str();
        i += 1;
        if !in_section {
            if arg == ROS_ARGS_FLAG {
                in_section = true;
            } else {
                parsed.user_args.push(arg.to_owned());
            }
            continue;
        }
        let mut value = |expected| take_value(args, &mut i, arg, expected);
        match arg {
            ROS_ARGS_FLAG => {}
            ROS_ARGS_END => in_section = false,
            "-p" | "--param" => {
                let rule = value("a rule 'name:=value'")?;
                let files = parsed.params_files.len();
                parsed.params.push(parse_param_rule(arg, rule, files)?);
            }
            "-r" | "--remap" => {
                let rule = value("a rule 'from:=to'")?;
                parsed.remaps.push(parse_remap_rule(arg, rule)?);
            }
            "--params-file" => {
                let file = value("a parameter file")?;
                parsed.params_files.push(non_empty_path(arg, file)?);
            }
            "--log-level" => {
                let rule = value("a level or a rule 'logger:=level'")?;
                parse_log_level(arg, rule, &mut parsed)?;
            }
            "--log-config-file" => {
                let file = value("a logging configuration file")?;
                parsed.log_config_file = Some(non_empty_path(arg, file)?);
            }
            "--log-file-name" => {
                let name = value("a log file name")?;
                if name.is_empty() {
                    return Err(invalid_value(arg, name, "the log file name is empty"));
                }
                parsed.log_file_name = Some(name.to_owned());
            }
            "-e" | "--enclave" => {
                let enclave = value("an enclave name")?;
                // rcl_validate_enclave_name: the rules of a namespace; the root is the default.
                if enclave != ROOT_NAMESPACE {
                    if let Some(reason) = absolute_name_problem(enclave, ENCLAVE_MAX_LENGTH) {
                        return Err(invalid_value(arg, enclave, reason));
                    }
                }
                parsed.enclave = Some(enclave.to_owned());
            }
            flag if LOG_FLAGS.contains(&flag) => parsed.flags.push(flag.to_owned()),
            _ => {
                return Err(RosArgsError::UnknownArgument {
                    arg: arg.to_owned(),
                    suggestion: suggest(arg).map(str::to_owned),
                })
            }
        }
    }
    parsed.node_name = remapped_node_name(&parsed.remaps, NODE_NAME).map(str::to_owned);
    let node = parsed.effective_node_name().to_owned();
    parsed.namespace = remapped_namespace(&parsed.remaps, &node).map(str::to_owned);
    Ok(parsed)
}

/// The value after the option `option`, at `args[*i]`, moving `*i` past it. A missing
/// value is one that is absent, `--`, or another option.
fn take_value<'a>(
    args: &'a [String],
    i: &mut usize,
    option: &str,
    expected: &'static str,
) -> Result<&'a str, RosArgsError> {
    match args.get(*i).map(String::as_str) {
        Some(v) if !known_options().any(|o| o == v) => {
            *i += 1;
            Ok(v)
        }
        _ => Err(RosArgsError::MissingValue {
            option: option.to_owned(),
            expected,
        }),
    }
}

fn non_empty_path(option: &str, path: &str) -> Result<PathBuf, RosArgsError> {
    if path.is_empty() {
        Err(invalid_value(option, path, "the file name is empty"))
    } else {
        Ok(PathBuf::from(path))
    }
}

/// `--log-level LEVEL` or `--log-level logger:=LEVEL`, into `parsed`.
fn parse_log_level(option: &str, rule: &str, parsed: &mut Parsed) -> Result<(), RosArgsError> {
    let invalid = |reason: String| invalid_value(option, rule, reason);
    match rule.split_once(":=") {
        None => parsed.log_level = Some(rule.parse().map_err(invalid)?),
        Some(("", _)) => return Err(invalid("the logger name before ':=' is empty".to_owned())),
        Some((logger, level)) => {
            let level: LogLevel = level.parse().map_err(invalid)?;
            match parsed.logger_levels.iter_mut().find(|(l, _)| l == logger) {
                Some(entry) => entry.1 = level,
                None => parsed.logger_levels.push((logger.to_owned(), level)),
            }
        }
    }
    Ok(())
}

/// The known option closest to `arg`, if it is close (a typo or a wrong dash count).
pub(super) fn suggest(arg: &str) -> Option<&'static str> {
    if !arg.starts_with('-') || arg.len() > 64 {
        return None;
    }
    known_options()
        .filter(|o| o.len() > 2)
        .map(|o| (strsim::levenshtein(arg, o), o))
        .filter(|(d, o)| *d <= 2.max(o.len() / 5))
        .min_by_key(|(d, _)| *d)
        .map(|(_, o)| o)
}
