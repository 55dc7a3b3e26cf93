on(table, mug).
on(table, glass).
on(table, plate).
