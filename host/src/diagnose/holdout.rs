//! The held-out selection, `--holdout EXPR`: comparisons of a condition with a number, joined
//! by `&&` (all must hold), e.g. `speed>=1.4` or `speed>1.2 && moisture<=20`; `group==NAME`
//! selects a group. Operators: `>=`, `<=`, `>`, `<`, `==`, `!=`.

use super::error::DiagnoseError;
use super::measured::Trial;

#[derive(Clone, Copy, Debug, PartialEq)]
enum Op {
    Ge,
    Le,
    Gt,
    Lt,
    Eq,
    Ne,
}

#[derive(Clone, Debug, PartialEq)]
enum Clause {
    Condition { index: usize, op: Op, value: f64 },
    Group { op: Op, name: String },
}

/// A parsed `--holdout` expression.
#[derive(Clone, Debug, PartialEq)]
pub struct Holdout {
    /// The expression as written.
    pub text: String,
    clauses: Vec<Clause>,
}

impl Holdout {
    /// Parses `text` against the condition names.
    pub fn parse(text: &str, conditions: &[String]) -> Result<Self, DiagnoseError> {
        let bad = |message: String| DiagnoseError::Holdout { text: text.to_owned(), message };
        let mut clauses = Vec::new();
        for part in text.split("&&").map(str::trim) {
            let ops = [(">=", Op::Ge), ("<=", Op::Le), ("==", Op::Eq), ("!=", Op::Ne), (">", Op::Gt), ("<", Op::Lt)];
            let (at, sym, op) = ops
                .iter()
                .filter_map(|(s, o)| part.find(s).map(|i| (i, *s, *o)))
                .min_by_key(|(i, s, _)| (*i, std::cmp::Reverse(s.len())))
                .ok_or_else(|| bad(format!("'{part}' has no comparison (>=, <=, >, <, ==, !=)")))?;
            let (name, value) = (part[..at].trim(), part[at + sym.len()..].trim());
            if name == "group" {
                if !matches!(op, Op::Eq | Op::Ne) {
                    return Err(bad("a group is compared with == or != only".into()));
                }
                clauses.push(Clause::Group { op, name: value.to_owned() });
                continue;
            }
            let index = conditions.iter().position(|c| c == name).ok_or_else(|| {
                bad(format!("'{name}' is not a condition (conditions: {}; or group)", conditions.join(", ")))
            })?;
            let value = value
                .parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| bad(format!("'{value}' is not a finite number")))?;
            clauses.push(Clause::Condition { index, op, value });
        }
        Ok(Self { text: text.to_owned(), clauses })
    }

    /// Whether a trial is held out.
    pub fn holds(&self, t: &Trial) -> bool {
        let cmp = |op: Op, a: f64, b: f64| match op {
            Op::Ge => a >= b,
            Op::Le => a <= b,
            Op::Gt => a > b,
            Op::Lt => a < b,
            Op::Eq => a == b,
            Op::Ne => a != b,
        };
        self.clauses.iter().all(|c| match c {
            Clause::Condition { index, op, value } => cmp(*op, t.conditions[*index], *value),
            Clause::Group { op, name } => (t.group == *name) == (*op == Op::Eq),
        })
    }
}
