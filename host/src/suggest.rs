//! "Did you mean" suggestions: the names closest to a mistyped one, by edit distance
//! (Levenshtein) with a bonus for shared structured-name segments.

/// Up to `max` names from `candidates` close to `name`, best first. A candidate is close when
/// its edit distance is at most a third of the longer name (at least 2), or when one contains
/// the other, or when they share the last segment of a structured name (`a.b.stiffness`).
pub fn close_names<'a>(name: &str, candidates: impl IntoIterator<Item = &'a str>, max: usize) -> Vec<String> {
    let last = |s: &str| s.rsplit('.').next().unwrap_or(s).to_owned();
    let name_last = last(name);
    let mut scored: Vec<(usize, String)> = candidates
        .into_iter()
        .filter_map(|c| {
            let d = levenshtein(name, c);
            let limit = (name.chars().count().max(c.chars().count()) / 3).max(2);
            let related = c.contains(name) || (!c.is_empty() && name.contains(c)) || last(c) == name_last;
            (d <= limit || related).then(|| (d, c.to_owned()))
        })
        .collect();
    scored.sort();
    scored.dedup_by(|a, b| a.1 == b.1);
    scored.into_iter().take(max).map(|(_, c)| c).collect()
}

/// The Levenshtein edit distance between two strings, in characters.
pub fn levenshtein(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    let mut cur = vec![0; b.len() + 1];
    for (i, ca) in a.chars().enumerate() {
        cur[0] = i + 1;
        for (j, cb) in b.iter().enumerate() {
            let sub = prev[j] + usize::from(ca != *cb);
            cur[j + 1] = sub.min(prev[j + 1] + 1).min(cur[j] + 1);
        }
        std::mem::swap(&mut prev, &mut cur);
    }
    prev[b.len()]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn distance_of_known_pairs() {
        assert_eq!(levenshtein("kitten", "sitting"), 3);
        assert_eq!(levenshtein("", "abc"), 3);
        assert_eq!(levenshtein("same", "same"), 0);
    }

    #[test]
    fn suggests_typos_and_segments() {
        let names = ["roller.k", "roller.c", "frame.mass", "roller_spring.stiffness"];
        assert_eq!(close_names("roler.k", names, 3)[0], "roller.k");
        assert!(close_names("spring.stiffness", names, 3).contains(&"roller_spring.stiffness".to_owned()));
        assert!(close_names("zzzzzzzzzz", names, 3).is_empty());
    }
}
