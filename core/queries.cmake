# Sources of the queries: one-shot (Chapter 2), plans and their verification.
