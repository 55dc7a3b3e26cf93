% The demo house: which rooms have a door between them, and where the robot starts.
door(hallway, kitchen).
door(hallway, livingroom).
door(hallway, bedroom).
door(X, Y) :- door_(Y, X).
door_(hallway, kitchen).
door_(hallway, livingroom).
door_(hallway, bedroom).

at(self, hallway).
handsFree(self).

% Where things belong when the house is tidy.
belongs(mug, kitchen).
belongs(book, livingroom).
belongs(socks, bedroom).

room(hallway).
room(kitchen).
room(livingroom).
room(bedroom).
