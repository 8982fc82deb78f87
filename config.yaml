# The default study: the paper's setup (Erkan et al., IROS 2010, Sec. V).
seed: 0
