# filled by the concern's implementation
