namespace demcal::dem {}
