C     HOLLERITH FORMAT: one feature, prints  name => value
      I = 42
      TYPE 10, I
   10 FORMAT(9HHOLLER =>,I5)
      STOP
      END
