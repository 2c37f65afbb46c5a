C     INT SUB: one feature, prints  name => value
      I = 2
      J = I - 9
      TYPE 10, J
   10 FORMAT($INTSUB => $I5)
      STOP
      END
