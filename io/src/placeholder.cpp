namespace demcal::io {}
