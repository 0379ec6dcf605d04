# expect: a case file must be a mapping
- just
- a list
